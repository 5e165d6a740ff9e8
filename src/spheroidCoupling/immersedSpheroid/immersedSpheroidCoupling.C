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

Description
    The immersed spheroid's coupling set up: the stencil and the fluid's
    response at it, the selected coupling with its restart file, and the
    model's external force (the load, the walls, the coupling).

\*---------------------------------------------------------------------------*/

#include "immersedSpheroid.H"
#include "IOdictionary.H"

#include <chrono>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedSpheroid::createCoupling(const pointField& X)
{
    const dictionary& dict = props_.dict();
    const label nv = host_->model().numShell();

    stencil_.reset(new immersedBoundaryStencil(mesh_, dict));
    stencil_->update(X);

    // Mean edge length of the shell [m] against the kernel width
    {
        const dpd::MeshTopology& topo = host_->model().topology();
        scalar sum = 0;
        for (const auto& e : topo.edges)
        {
            sum += mag(X[e.i] - X[e.j]);
        }
        const scalar ds = sum/max(label(topo.edges.size()), label(1));
        Info<< "Shell: " << nv << " vertices, mean edge length " << ds
            << " m; kernel " << stencil_->kernel().type() << ", width h from "
            << gMin(stencil_->h()) << " to " << gMax(stencil_->h()) << " m"
            << nl;
        stencil_->checkSpacing(ds);
    }

    fluid_.reset
    (
        new immersedFluidResponse(mesh_, stencil_(), rho_, nu_, deltaT_)
    );
    const scalar Mf = fluid_->fluidMass(nv);
    Info<< "Fluid mass dragged by a shell vertex (all moving together): "
        << Mf << " kg; DPD shell vertex mass "
        << params_.units.massToSI(params_.vertexMass)
        << " kg, core particle mass " << params_.units.massToSI(params_.mass)
        << " kg" << nl;

    const scalar Kf = fluid_->stiffness(nv);
    Info<< "Fluid-side stiffness of the coupling (force per velocity change"
        << " in one fluid step, all vertices together): " << Kf << " kg/s"
        << " (inertia alone, M_f/deltaT: " << Mf/deltaT_ << " kg/s)" << nl;
    const bool film = wall_.valid() && wall_->lubricated();
    files_->writeSetup
    (
        Kf, Mf/deltaT_, film ? wall_->filmSetup() : scalarList(),
        wallFilmOnFluid()
    );

    spheroidCouplingContext ctx
    {
        params_, nv, deltaT_, Mf, Kf, props_.options().seed,
        props_.options().lambda
    };
    coupling_ = spheroidCoupling::New(dict.subOrEmptyDict("coupling"), ctx);
    Info<< "Coupling: " << coupling_->description().c_str() << nl;
}


void Foam::immersedSpheroid::startCoupling()
{
    const label nv = host_->model().numShell();
    const word startName = runTime_.timeName();
    if (!spheroidState::found(runTime_, startName, props_.body()))
    {
        host_->setReference();
        writeAll();
        if (!inSet_)
        {
            spheroidState::markComplete(runTime_);
        }
        return;
    }

    // Restart: the coupling's state
    IOdictionary cs
    (
        IOobject
        (
            "coupling", startName, spheroidState::bodyDir(props_.body()),
            runTime_,
            IOobject::MUST_READ, IOobject::NO_WRITE, false
        )
    );
    const List<vector> F(cs.get<List<vector>>("couplingForce"));
    if (F.size() != nv)
    {
        FatalIOErrorInFunction(cs)
            << F.size() << " coupling forces in " << cs.name() << ", "
            << nv << " shell vertices expected" << exit(FatalIOError);
    }
    forAll(F, i)
    {
        Fc_.col(i) = dpd::Vec3(F[i].x(), F[i].y(), F[i].z());
    }
    // (a diagnostic of momentum.dat: zero in states that predate it)
    const vector Fe(cs.lookupOrDefault<vector>("externalForce", Zero));
    Fext_ = dpd::Vec3(Fe.x(), Fe.y(), Fe.z());
    coupling_->readState(cs);
}


void Foam::immersedSpheroid::attachCouplingForce()
{
    host_->model().setExternalForce
    (
        [this](const dpd::Points& x, const dpd::Points& v, double, dpd::Points& f)
        {
            if (!active_) return;
            const label nv = host_->model().numShell();
            const dpd::Vec3 before = f.leftCols(nv).rowwise().sum();
            host_->load().addForce(x, nv, f);
            if (wall_.valid())
            {
                const auto t0 = std::chrono::steady_clock::now();
                wall_->addForces(x, v, nv, host_->model().stepCount(), f);
                times_.wallClock +=
                    std::chrono::duration<double>
                    (
                        std::chrono::steady_clock::now() - t0
                    ).count();
            }
            if (contact_.cols())
            {
                f.leftCols(nv) += contact_;
            }
            Fext_ = dpd::Vec3(f.leftCols(nv).rowwise().sum()) - before;
            coupling_->force(x, v, host_->model().stepCount(), u_, f, Fc_);
        }
    );
}


// ************************************************************************* //
