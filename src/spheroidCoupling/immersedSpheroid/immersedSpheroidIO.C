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
#include "spheroidInteriorIndicator.H"

#include <cmath>
#include "IOdictionary.H"
#include "IOField.H"
#include "passiveParticleCloud.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedSpheroid::writeCoupling(const dpd::Points& Fc) const
{
    const unsigned int oldPrecision = IOstream::defaultPrecision();
    IOstream::defaultPrecision(max(oldPrecision, 17u));

    IOdictionary cs
    (
        IOobject
        (
            "coupling", runTime_.timeName(),
            spheroidState::bodyDir(props_.body()), runTime_,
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
    passiveParticleCloud cloud(mesh_, "spheroid", IDLList<passiveParticle>());
    DynamicList<vector> Uv, Fv;
    DynamicList<label> id;
    addToCloud(cloud, Uv, Fv, id);
    cloud.write();
    writeCloudFields(mesh_, Uv, Fv, id, nullptr);
}


void Foam::immersedSpheroid::addToCloud
(
    passiveParticleCloud& cloud,
    DynamicList<vector>& Uv,
    DynamicList<vector>& Fv,
    DynamicList<label>& id
) const
{
    // Each processor holds the vertices in its own cells
    const pointField X(shellPoints());
    const scalar vUnit = params_.units.velocityToSI(1);
    const dpd::Points& v = host_->model().velocities();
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
}


void Foam::immersedSpheroid::writeCloudFields
(
    const fvMesh& mesh,
    const UList<vector>& U,
    const UList<vector>& f,
    const UList<label>& vertex,
    const UList<label>* body
)
{
    const auto io = [&](const word& name)
    {
        return IOobject
        (
            name, mesh.time().timeName(), cloud::prefix/"spheroid", mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        );
    };
    IOField<vector>(io("U"), U).write();
    IOField<vector>(io("f"), f).write();
    IOField<label>(io("vertex"), vertex).write();
    if (body)
    {
        IOField<label>(io("body"), *body).write();
    }
}


Foam::scalarList Foam::immersedSpheroid::membraneFluxes()
{
    // Collective (the stencil's interpolation): every processor calls it
    const volVectorField& U = mesh_.lookupObject<volVectorField>("U");
    vectorField uX;
    stencil_->update(shellPoints());
    stencil_->interpolate(U.primitiveField(), uX);
    return
        fluxMeter_->fluxes(host_->model(), params_.units, uX, runTime_.value());
}


void Foam::immersedSpheroid::writeAll()
{
    const scalarList fluxes(membraneFluxes());
    host_->writeState(deltaT_/nSub_);
    writeCoupling(Fc_);
    host_->writeOutputs(fluxes);
    if (!inSet_)
    {
        writeCloud();       // (a set writes one cloud of all its bodies)
    }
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
                host_->writeRow(fluxes);
            }
        }
        return;
    }

    host_->checkWritable();
    writeAll();

    // After runTime.write() (the solver's order): the time's last file
    // (a set marks it once all its bodies wrote)
    if (!inSet_)
    {
        spheroidState::markComplete(runTime_);
    }
}


void Foam::immersedSpheroid::indicator(volScalarField& I) const
{
    // Over the kernel's half support
    spheroidInteriorIndicator
    (
        shellPoints(), host_->model().triangles(),
        stencil_->kernel().support()*gMax(stencil_->h()), I
    );
}


// ************************************************************************* //
