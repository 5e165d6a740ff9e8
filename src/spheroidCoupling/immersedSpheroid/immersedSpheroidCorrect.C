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

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedSpheroid::failStep(const dpd::InstabilityError& err)
{
    const word failedAt = runTime_.timeName();

    // The start of this fluid step: U, p, phi are still those of t^n
    restoreStep();
    runTime_.setTime(runTime_.value() - deltaT_, runTime_.timeIndex() - 1);
    writeAll();
    runTime_.writeNow();
    spheroidState::markComplete(runTime_);

    FatalErrorInFunction
        << "The DPD spheroid became unstable in the fluid step to t = "
        << failedAt << " s:" << nl << "    " << err.what() << nl
        << "The last good state (fluid and spheroid), t = "
        << runTime_.timeName() << " s, is written to "
        << runTime_.path()/runTime_.timeName() << nl
        << "Reduce deltaT, the coupling's zeta or the load; the run can"
        << " continue from there (startFrom latestTime)"
        << exit(FatalError);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedSpheroid::correct
(
    const volVectorField& U,
    volVectorField& fB
)
{
    beginStep(U);
    try
    {
        for (label k = 0; k < nSub_; ++k)
        {
            subStep();
        }
        endSubSteps();
    }
    catch (const dpd::InstabilityError& err)
    {
        failStep(err);
    }
    spreadForce(fB);
}


void Foam::immersedSpheroid::beginStep(const volVectorField& U)
{
    if (mag(runTime_.deltaTValue() - deltaT_) > 1e-9*deltaT_)
    {
        FatalErrorInFunction
            << "deltaT changed from " << deltaT_ << " to "
            << runTime_.deltaTValue() << " s: the DPD sub-steps need a"
            << " constant fluid step (switch adjustTimeStep off)"
            << exit(FatalError);
    }

    const dpd::UnitScaling& units = params_.units;
    const label nv = host_->model().numShell();
    times_.startStep();

    // 0. A shell that moves more than a kernel width h per fluid step
    //    outruns its stencil (and may leave the mesh): named here, with
    //    its speed and Courant number max|v| deltaT/h
    {
        const scalar vMax =
            units.velocityToSI(1)
           *host_->model().velocities().leftCols(nv).colwise().norm()
           .maxCoeff();
        // (h is the same on every processor: no reduction)
        const scalar hMin = min(stencil_->h());
        const scalar co = vMax*deltaT_/hMin;
        if (!(co <= 1))
        {
            FatalErrorInFunction
                << "At t = " << runTime_.timeName() << " s a shell vertex"
                << bodyWords().c_str() << " moves at " << vMax << " m/s: Courant"
                << " number max|v| deltaT/h = " << co << " > 1 (h = " << hMin
                << " m, deltaT = " << deltaT_ << " s). Reduce deltaT, or check"
                << " the spheroid's 'velocity' and the flow's boundary"
                << " conditions"
                << exit(FatalError);
        }
    }

    // 1. Stencil at X(t^n), u^n at the vertices
    const pointField X(shellPoints());
    stencil_->update(X);
    stencil_->interpolate(U.primitiveField(), uSI_);
    const scalar vUnit = units.velocityToSI(1);
    forAll(uSI_, i)
    {
        u_.col(i) = dpd::Vec3(uSI_[i].x(), uSI_[i].y(), uSI_[i].z())/vUnit;
    }
    fluxMeter_->addStep(uSI_);
    if (coupling_->usesFluidResponse())
    {
        scalarField K, M;
        fluid_->vertexResponse(nv, K, M);
        coupling_->setFluidResponse(K, M);
    }
    times_.interpolation += times_.lap();

    // 2. The DPD sub-steps, u held: subStep() nSub times, endSubSteps()
    host_->saveStep();
    lastFc_ = Fc_;
    lastFext_ = Fext_;
    J_.setZero();
    Jext_.setZero();
    coupling_->beginStep(host_->model(), u_, Fc_, J_);
    active_ = true;
}


void Foam::immersedSpheroid::subStep()
{
    // (timed here: in a set the bodies' sub-steps interleave)
    const scalar t0 = couplingPhaseTimes::cpuSeconds();
    const scalar dt = params_.timeStep;
    FcOld_ = Fc_;
    const dpd::Vec3 FextOld = Fext_;
    host_->model().step();
    J_ += (0.5*dt)*(FcOld_ + Fc_);
    Jext_ += (0.5*dt)*(FextOld + Fext_);
    times_.dpdSubSteps += couplingPhaseTimes::cpuSeconds() - t0;
}


void Foam::immersedSpheroid::shellPositionsSI(dpd::Points& x) const
{
    const label nv = host_->model().numShell();
    x = params_.units.length()*host_->model().positions().leftCols(nv);
}


void Foam::immersedSpheroid::setContactForce(const dpd::Points& F)
{
    contact_ = F/params_.units.force();
}


void Foam::immersedSpheroid::restoreStep()
{
    active_ = false;
    host_->restoreStep();
    Fc_ = lastFc_;
    Fext_ = lastFext_;
}


void Foam::immersedSpheroid::endSubSteps()
{
    active_ = false;
    times_.lap();           // (the sub-steps are timed by subStep)
    coupling_->endStep(host_->model(), u_, J_);
    times_.dpdSubSteps += times_.lap();
}


void Foam::immersedSpheroid::spreadForce(volVectorField& fB)
{
    times_.lap();           // (a set's other bodies since endSubSteps)

    // 3. The reaction to the fluid: -J/deltaT [N], as f/rho
    const dpd::UnitScaling& units = params_.units;
    const label nv = host_->model().numShell();
    const scalar impulseUnit = units.force()*units.time();
    vectorField Fk(nv);
    forAll(Fk, i)
    {
        FfluidSI_[i] = -impulseUnit/deltaT_*vector(J_(0, i), J_(1, i), J_(2, i));
        Fk[i] = FfluidSI_[i]/rho_;
    }
    stencil_->spread(Fk, fB);
    times_.spreading += times_.lap();

    if (files_->active())
    {
        files_->momentumRow
        (
            momentum(),
            -deltaT_*sum(FfluidSI_),
            impulseUnit*vector(Jext_.x(), Jext_.y(), Jext_.z())
        );
    }
    ++times_.nSteps;
}


bool Foam::immersedSpheroid::implicitDrag() const
{
    return coupling_->implicitFluidDrag() > 0;
}


void Foam::immersedSpheroid::dragCoefficient(volScalarField& beta) const
{
    beta.primitiveFieldRef() = 0;   // spread() corrects the boundaries
    const scalarField zeta
    (
        host_->model().numShell(),
        coupling_->implicitFluidDrag()/rho_
    );
    stencil_->spread(zeta, beta);
}


bool Foam::immersedSpheroid::wallFilmOnFluid() const
{
    return wall_.valid() && wall_->filmOnFluid();
}


void Foam::immersedSpheroid::wallFilmCoefficient
(
    const volVectorField& U,
    volScalarField& beta,
    volVectorField& source
) const
{
    beta.primitiveFieldRef() = 0;   // spread() corrects the boundaries
    source.primitiveFieldRef() = Zero;
    const label nv = host_->model().numShell();
    Eigen::VectorXd gamma;
    dpd::Points normal;
    vectorField resolved;
    const bool measured = wall_->measuredResolved();
    if (measured)
    {
        wall_->updateWallVelocity(U);
    }
    wall_->filmFriction
    (
        host_->model().positions(), nv, gamma, normal,
        measured ? &resolved : nullptr
    );
    const scalar unit = params_.units.frictionToSI(1)/rho_;
    scalarField c(nv);
    forAll(c, i)
    {
        c[i] = unit*gamma[i];
    }
    stencil_->spread(c, beta);
    if (measured)
    {
        stencil_->spread(vectorField(resolved/rho_), source);
    }
}


Foam::vector Foam::immersedSpheroid::momentum() const
{
    const label nv = host_->model().numShell();
    const dpd::Points& v = host_->model().velocities();
    // Shell vertices (mass rho_s A0tot/Nv) only when they carry momentum
    dpd::Vec3 P = params_.mass*dpd::Vec3(v.rightCols(v.cols() - nv).rowwise().sum());
    if (coupling_->massiveShell())
    {
        P += params_.vertexMass*dpd::Vec3(v.leftCols(nv).rowwise().sum());
    }
    const scalar unit = params_.units.massToSI(1)*params_.units.velocityToSI(1);
    return unit*vector(P.x(), P.y(), P.z());
}


void Foam::immersedSpheroid::report(const volVectorField& U) const
{
    const vector Pf = rho_*gSum(U.primitiveField()*mesh_.V().field());
    const vector Pp = momentum();
    const vector Ff = sum(FfluidSI_);
    Info<< "Spheroid" << bodyWords().c_str() << ": momentum fluid " << Pf
        << " particles " << Pp
        << " total " << Pf + Pp << " [kg m/s]; force on the fluid "
        << Ff << " N" << endl;
    files_->balanceRow(Pf, Pp, Ff);

    if (wall_.valid())
    {
        label n = 0;
        const scalar dMin =
            wall_->nearestWall(shellPoints(), 10*wall_->range(), n);
        Info<< "Spheroid: nearest wall distance " << dMin << " m, "
            << n << " vertices in the contact range" << endl;
        vector F = Zero;
        label nFilm = 0;
        if (wall_->lubricated())
        {
            F =
                wall_->filmForce
                (
                    host_->model().positions(), host_->model().velocities(),
                    host_->model().numShell(), nFilm
                );
            Info<< "Spheroid: wall film force " << F << " N on " << nFilm
                << " vertices" << endl;
        }
        files_->wallRow(dMin, n, F, nFilm);
    }
}


void Foam::immersedSpheroid::summary(const scalar cpuPU) const
{
    times_.summary
    (
        cpuPU, host_->model(), nSub_,
        immersedSpheroidFiles::path(runTime_, "profile.dat", props_.body())
    );
}


// ************************************************************************* //
