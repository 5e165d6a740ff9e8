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

#include <ctime>
#include "OFstream.H"
#include "Tuple2.H"

// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::scalar Foam::immersedSpheroid::cpuSeconds()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::immersedSpheroid::correct
(
    const volVectorField& U,
    volVectorField& fB
)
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
    const label nv = model_->numShell();
    scalar t0 = cpuSeconds();
    const auto lap = [&t0]()
    {
        const scalar t = cpuSeconds(), dt = t - t0;
        t0 = t;
        return dt;
    };

    // 0. A shell that moves more than a kernel width h per fluid step
    //    outruns its stencil (and may leave the mesh): named here, with
    //    its speed and Courant number max|v| deltaT/h
    {
        const scalar vMax =
            units.velocityToSI(1)
           *model_->velocities().leftCols(nv).colwise().norm().maxCoeff();
        // (h is the same on every processor: no reduction)
        const scalar hMin = min(stencil_->h());
        const scalar co = vMax*deltaT_/hMin;
        if (!(co <= 1))
        {
            FatalErrorInFunction
                << "At t = " << runTime_.timeName() << " s a shell vertex"
                << " moves at " << vMax << " m/s: Courant number max|v|"
                << " deltaT/h = " << co << " > 1 (h = " << hMin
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
    if (rowSteps_++ == 0)
    {
        rowU0_ = uSI_;
        rowUSum_ = uSI_;
    }
    else
    {
        rowUSum_ += uSI_;
    }
    if (coupling_->usesFluidResponse())
    {
        scalarField K, M;
        vertexFluidResponse(K, M);
        coupling_->setFluidResponse(K, M);
    }
    cpuInterp_ += lap();

    // 2. The DPD sub-steps, u held
    lastX_ = model_->positions();
    lastV_ = model_->velocities();
    lastF_ = model_->forces();
    lastFc_ = Fc_;
    lastFext_ = Fext_;
    lastStep_ = model_->stepCount();

    const scalar dt = params_.timeStep;
    J_.setZero();
    coupling_->beginStep(*model_, u_, Fc_, J_);
    dpd::Points FcOld(3, nv);
    dpd::Vec3 Jext(dpd::Vec3::Zero());

    try
    {
        active_ = true;
        for (label k = 0; k < nSub_; ++k)
        {
            FcOld = Fc_;
            const dpd::Vec3 FextOld = Fext_;
            model_->step();
            J_ += (0.5*dt)*(FcOld + Fc_);
            Jext += (0.5*dt)*(FextOld + Fext_);
        }
        active_ = false;
        coupling_->endStep(*model_, u_, J_);
    }
    catch (const dpd::InstabilityError& err)
    {
        active_ = false;
        const word failedAt = runTime_.timeName();

        // The start of this fluid step: U, p, phi are still those of t^n
        model_->setState(lastX_, lastV_, lastF_, lastStep_);
        Fc_ = lastFc_;
        Fext_ = lastFext_;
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
    cpuDpd_ += lap();

    // 3. The reaction to the fluid: -J/deltaT [N], as f/rho
    const scalar impulseUnit = units.force()*units.time();
    vectorField Fk(nv);
    forAll(Fk, i)
    {
        FfluidSI_[i] = -impulseUnit/deltaT_*vector(J_(0, i), J_(1, i), J_(2, i));
        Fk[i] = FfluidSI_[i]/rho_;
    }
    stencil_->spread(Fk, fB);
    cpuSpread_ += lap();

    if (momentumDat_)
    {
        const scalar unit = units.force()*units.time();
        const vector P1 = momentum();
        const vector Jf = -deltaT_*sum(FfluidSI_);
        *momentumDat_
            << runTime_.value() << ' ' << P1.x() << ' ' << P1.y() << ' '
            << P1.z() << ' ' << Jf.x() << ' ' << Jf.y() << ' ' << Jf.z()
            << ' ' << unit*Jext.x() << ' ' << unit*Jext.y() << ' '
            << unit*Jext.z() << nl;
    }
    ++nSteps_;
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
        model_->numShell(),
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
    const label nv = model_->numShell();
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
        model_->positions(), nv, gamma, normal, measured ? &resolved : nullptr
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
    const label nv = model_->numShell();
    const dpd::Points& v = model_->velocities();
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
    Info<< "Spheroid: momentum fluid " << Pf << " particles " << Pp
        << " total " << Pf + Pp << " [kg m/s]; force on the fluid "
        << Ff << " N" << endl;
    if (balanceDat_)
    {
        const vector P = Pf + Pp;
        *balanceDat_
            << runTime_.value()
            << ' ' << Pf.x() << ' ' << Pf.y() << ' ' << Pf.z()
            << ' ' << Pp.x() << ' ' << Pp.y() << ' ' << Pp.z()
            << ' ' << P.x() << ' ' << P.y() << ' ' << P.z()
            << ' ' << Ff.x() << ' ' << Ff.y() << ' ' << Ff.z() << endl;
    }

    if (wall_.valid())
    {
        const pointField X(shellPoints());
        scalar dMin = GREAT;
        label n = 0;
        forAll(X, i)
        {
            vector dir;
            const scalar d = wall_->distance(X[i], 10*wall_->range(), dir);
            dMin = min(dMin, d);
            n += (d < wall_->range());
        }
        Info<< "Spheroid: nearest wall distance " << dMin << " m, "
            << n << " vertices in the contact range" << endl;
        vector F = Zero;
        label nFilm = 0;
        if (wall_->lubricated())
        {
            F =
                wall_->filmForce
                (
                    model_->positions(), model_->velocities(),
                    model_->numShell(), nFilm
                );
            Info<< "Spheroid: wall film force " << F << " N on " << nFilm
                << " vertices" << endl;
        }
        if (wallDat_)
        {
            *wallDat_
                << runTime_.value() << ' ' << dMin << ' ' << n
                << ' ' << F.x() << ' ' << F.y() << ' ' << F.z()
                << ' ' << nFilm << endl;
        }
    }
}


void Foam::immersedSpheroid::summary(const scalar cpuPU) const
{
    const scalar n = max(nSteps_, label(1));
    const scalar total = cpuPU + cpuInterp_ + cpuDpd_ + cpuSpread_;
    const scalar share = 100/max(total, VSMALL);

    // The DPD phases (shares of their summed clock time, applied to the
    // sub-steps' CPU time)
    const dpd::StepTimes& st = model_->stepTimes();
    const scalar dpdClock =
        st.shell + st.corePairs + st.bounceBack + st.external + st.integrator;
    const scalar dpdScale = cpuDpd_/max(dpdClock, VSMALL);
    const List<Tuple2<word, scalar>> phases
    ({
        {"pressureVelocity", cpuPU},
        {"interpolation", cpuInterp_},
        {"spreading", cpuSpread_},
        {"dpdSubSteps", cpuDpd_},
        {"dpdShell", dpdScale*st.shell},
        {"dpdCorePairsAndContainment", dpdScale*st.corePairs},
        {"dpdBounceBack", dpdScale*st.bounceBack},
        {"dpdWallContact", dpdScale*wallClock_},
        {"dpdLoadAndCoupling", dpdScale*(st.external - wallClock_)},
        {"dpdIntegrator", dpdScale*st.integrator}
    });

    Info<< nl << "spheroidFoam CPU time per fluid step (" << nSteps_
        << " steps, " << nSub_ << " DPD sub-steps each, " << model_->numShell()
        << " shell vertices + " << model_->numCore() << " core):" << nl;
    for (const auto& p : phases)
    {
        Info<< "    " << p.first() << ": " << p.second()/n << " s ("
            << share*p.second() << " %)" << nl;
    }
    Info<< "    coupling + DPD share: "
        << share*(cpuInterp_ + cpuSpread_ + cpuDpd_) << " %" << nl << endl;

    if (Pstream::master())
    {
        OFstream os(outputFile("profile.dat"));
        os  << "# profile.dat: CPU time of the master per fluid step, by"
            << " phase (" << nSteps_ << " steps, " << nSub_ << " DPD"
            << " sub-steps each); the dpd* rows after dpdSubSteps split it"
            << nl << "# phase secondsPerStep percentOfStep" << nl;
        for (const auto& p : phases)
        {
            os  << p.first() << ' ' << p.second()/n << ' '
                << share*p.second() << nl;
        }
    }
}


// ************************************************************************* //
