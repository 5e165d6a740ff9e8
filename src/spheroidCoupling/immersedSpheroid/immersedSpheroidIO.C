/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | spheroidFoam: cancer spheroids in microchannels
   \\    /   O peration     | built on OpenFOAM: The Open Source CFD Toolbox
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2026 spheroidFoam developers
-------------------------------------------------------------------------------
License
    This file is part of spheroidFoam.

    spheroidFoam is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by
    the Free Software Foundation, either version 3 of the License, or
    (at your option) any later version.

    spheroidFoam is distributed in the hope that it will be useful, but
    WITHOUT ANY WARRANTY; without even the implied warranty of
    MERCHANTABILITY or FITNESS FOR A PARTICULAR PURPOSE.  See the GNU
    General Public License for more details.

    You should have received a copy of the GNU General Public License
    along with spheroidFoam (LICENSE).  If not, see
    <http://www.gnu.org/licenses/>.
\*---------------------------------------------------------------------------*/

#include "immersedSpheroid.H"
#include "spheroidContinuation.H"

#include <cmath>
#include "IOdictionary.H"
#include "IOField.H"
#include "passiveParticleCloud.H"

#include "meshCheck.h"
#include "netFlux.h"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedSpheroid::writeCoupling(const dpd::Points& Fc) const
{
    const unsigned int oldPrecision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(max(oldPrecision, 17u));

    IOdictionary cs
    (
        IOobject
        (
            "coupling", runTime_.timeName(), spheroidState::dirName, runTime_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        )
    );
    cs.note() = "coupling state of the immersed spheroid (model units)";
    List<vector> F(Fc.cols());
    forAll(F, i)
    {
        F[i] = vector(Fc(0, i), Fc(1, i), Fc(2, i));
    }
    cs.add("couplingForce", F);
    cs.add("externalForce", vector(Fext_.x(), Fext_.y(), Fext_.z()));
    coupling_->writeState(cs);
    cs.regIOobject::write();

    IOstream::defaultPrecision(oldPrecision);
}


void Foam::immersedSpheroid::writeCloud() const
{
    // Each processor holds the vertices in its own cells
    const pointField X(shellPoints());
    const scalar vUnit = params_.units.velocityToSI(1);
    const dpd::Points& v = model_->velocities();

    passiveParticleCloud cloud(mesh_, "spheroid", IDLList<passiveParticle>());
    DynamicList<vector> Uv, Fv;
    DynamicList<label> id;
    forAll(X, i)
    {
        const label celli = mesh_.findCell(X[i]);
        if (celli >= 0)
        {
            cloud.addParticle(new passiveParticle(mesh_, X[i], celli));
            Uv.append(vUnit*vector(v(0, i), v(1, i), v(2, i)));
            Fv.append(FfluidSI_.size() ? -FfluidSI_[i] : vector::zero);
            id.append(i);
        }
    }
    cloud.write();

    const auto io = [&](const word& name)
    {
        return IOobject
        (
            name, runTime_.timeName(), cloud::prefix/"spheroid", mesh_,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
    };
    IOField<vector>(io("U"), Uv).write();
    IOField<vector>(io("f"), Fv).write();
    IOField<label>(io("vertex"), id).write();
}


Foam::List<Foam::string> Foam::immersedSpheroid::fluxColumns()
{
    return
    {
        "throughFlux [m^3/s]  (fluid passing through the membrane since the"
        " last row: the flux of u - v through the half of the shell that"
        " faces the flow, n.e > 0, e along the mean of u; u the fluid velocity"
        " at the vertices averaged over the interval (trapezoidal) and freed"
        " of its net flux through the shell, v their mean velocity)",
        "volumeRate [m^3/s]  (dV/dt of the enclosed volume since the last row:"
        " the net leak into the membrane)"
    };
}


Foam::scalarList Foam::immersedSpheroid::membraneFluxes()
{
    // Collective (the stencil's interpolation): every processor calls it
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    const pointField X(shellPoints());
    vectorField uX;
    stencil_->update(X);
    stencil_->interpolate(U.primitiveField(), uX);

    const label nv = model_->numShell();
    const dpd::UnitScaling& units = params_.units;
    const scalar vUnit = units.velocityToSI(1);
    const dpd::Points x = model_->positions().leftCols(nv);
    const scalar interval = runTime_.value() - rowTime_;
    const bool stepped = rowSteps_ > 0 && interval > 0;

    // u over the interval (trapezoidal: the steps' u^n, half the first and
    // the last), freed of its net flux (the flow's is zero, the
    // interpolation's is not: netFlux.h), less v
    if (stepped)
    {
        uX = (rowUSum_ + 0.5*(uX - rowU0_))/rowSteps_;
    }
    dpd::Points w(3, nv);
    for (label i = 0; i < nv; ++i)
    {
        w.col(i) = dpd::Vec3(uX[i].x(), uX[i].y(), uX[i].z())/vUnit;
    }
    dpd::removeNetFlux(model_->triangles(), x, w);
    w -=
        stepped
      ? dpd::Points((x - rowX_)/units.timeToModel(interval))
      : dpd::Points(model_->velocities().leftCols(nv));

    // Signed over the downstream half: a porous membrane lets the flow
    // through there, while thermal jitter of the vertices averages out
    const vector e = sum(uX)/(mag(sum(uX)) + VSMALL);
    const dpd::Vec3 e3(e.x(), e.y(), e.z());
    scalar through = 0;
    for (const dpd::Triangle& t : model_->triangles())
    {
        const dpd::Vec3 an =
            0.5*(x.col(t[1]) - x.col(t[0])).cross(x.col(t[2]) - x.col(t[0]));
        if (an.dot(e3) > 0)
        {
            through += an.dot(w.col(t[0]) + w.col(t[1]) + w.col(t[2]))/3;
        }
    }
    through *= units.toSI(dpd::Quantity::Area, 1)*vUnit;

    scalar rate = 0;
    if (stepped)
    {
        dpd::TriMesh now = model_->shell(), before = now;
        before.x = rowX_;
        rate =
            units.toSI
            (
                dpd::Quantity::Volume,
                dpd::signedVolume(now) - dpd::signedVolume(before)
            )/interval;
    }

    rowX_ = x;
    rowTime_ = runTime_.value();
    rowSteps_ = 0;
    return {through, rate};
}


void Foam::immersedSpheroid::writeAll()
{
    const scalarList fluxes(membraneFluxes());
    currentState().write(runTime_, params_.units);
    writeCoupling(Fc_);
    if (vtk_)
    {
        vtk_->write(runTime_, *model_, *load_);
        data_->write(runTime_, *model_, *load_, fluxes);
    }
    writeCloud();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedSpheroid::write()
{
    if (!runTime_.writeTime())
    {
        // output { interval }: rows of spheroid.dat between write times,
        // every round(interval/deltaT) fluid steps, counted from t = 0 so
        // that a restart keeps the rhythm
        if (props_.outputInterval() > 0)
        {
            const label every =
                max(label(1), label(std::llround(props_.outputInterval()/deltaT_)));
            const label index = std::llround(runTime_.value()/deltaT_);
            if (index % every == 0)
            {
                const scalarList fluxes(membraneFluxes());
                if (data_)
                {
                    data_->write(runTime_, *model_, *load_, fluxes);
                }
            }
        }
        return;
    }

    checkWritableState(runTime_, *model_);
    writeAll();

    // After runTime.write() (the solver's order): the time's last file
    spheroidState::markComplete(runTime_);
}


void Foam::immersedSpheroid::indicator(volScalarField& I) const
{
    // Signed distance of a cell centre to the membrane: from the nearest
    // vertex j, s = n_j . (x - X_j) (n_j the area-weighted vertex normal,
    // outward), smoothed Heaviside of width w = the kernel's half support
    const pointField X(shellPoints());
    const dpd::TriMesh shell = model_->shell();
    vectorField n(X.size(), Zero);
    for (const auto& t : shell.tri)
    {
        const vector a = X[t[1]] - X[t[0]], b = X[t[2]] - X[t[0]];
        const vector an = 0.5*(a ^ b);
        n[t[0]] += an;
        n[t[1]] += an;
        n[t[2]] += an;
    }
    n /= mag(n) + VSMALL;

    const scalar w = stencil_->kernel().support()*gMax(stencil_->h());
    boundBox bb(X, false);
    bb.inflate(0);
    bb.min() -= vector::one*w;
    bb.max() += vector::one*w;

    scalarField& If = I.primitiveFieldRef();
    If = 0;
    const vectorField& C = mesh_.C();
    forAll(C, celli)
    {
        const point& x = C[celli];
        if (!bb.contains(x))
        {
            continue;
        }
        label j = 0;
        scalar best = GREAT;
        forAll(X, k)
        {
            const scalar d2 = magSqr(x - X[k]);
            if (d2 < best)
            {
                best = d2;
                j = k;
            }
        }
        const scalar s = (n[j] & (x - X[j]));
        if (s <= -w)
        {
            If[celli] = 1;
        }
        else if (s < w)
        {
            const scalar r = s/w;
            If[celli] = 0.5*(1 - r - std::sin(constant::mathematical::pi*r)/constant::mathematical::pi);
        }
    }
    I.correctBoundaryConditions();
}


// ************************************************************************* //
