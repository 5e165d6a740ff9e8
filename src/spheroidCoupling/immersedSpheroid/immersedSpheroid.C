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
#include "pstreamWorkShare.H"
#include "spheroidEntryChecks.H"
#include "IOdictionary.H"

#include "derivedProperties.h"
#include "shapeObservables.h"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(immersedSpheroid, 0);
}

const Foam::wordList& Foam::immersedSpheroid::entries()
{
    // (viscosityRatio: only to say where it moved)
    static const wordList e
    ({
        "centre", "velocity", "kernel", "coupling", "wall", "shareDpdWork",
        "viscosityRatio"
    });
    return e;
}


Foam::label Foam::immersedSpheroid::subSteps
(
    const spheroidProperties& props,
    const scalar deltaT
)
{
    using namespace spheroidFoam;

    const dpd::ModelParameters p0 = props.modelParameters(-1);
    const dpd::TimeStepEstimate est = dpd::estimateTimeStep(p0);
    const scalar stable = p0.units.timeToSI(est.stable);

    const dictionary& cd = props.dict().subOrEmptyDict("coupling");
    const label nMin = label(std::ceil(deltaT/stable*(1 - 1e-12)));
    const label n = getLabelOrDefault(cd, "nSubSteps", nMin, 1);
    if (n < nMin)
    {
        FatalIOErrorInFunction(cd)
            << "Entry 'nSubSteps' = " << n << " in " << cd.name()
            << " gives a DPD step deltaT/nSubSteps = " << deltaT/n
            << " s above the stable DPD step " << stable << " s (timeStepSafety "
            << est.safety << " x the limit of the " << est.limitingTerm.c_str()
            << "): use nSubSteps >= " << nMin
            << exit(FatalIOError);
    }
    return n;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedSpheroid::readControls()
{
    using namespace spheroidFoam;

    // rho: the solver is kinematic, the spheroid's forces are in N
    IOdictionary transport
    (
        IOobject
        (
            "transportProperties",
            runTime_.constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    if (!transport.found("rho", keyType::LITERAL))
    {
        FatalIOErrorInFunction(transport)
            << "Entry 'rho' [kg/m3] not found in dictionary "
            << transport.name() << ": the fluid density is required when"
            << " constant/spheroidProperties exists (the spheroid's forces"
            << " [N] enter the kinematic momentum equation as f/rho)"
            << exit(FatalIOError);
    }
    rho_ = getInRange(transport, "rho", 0, 1e5, true, false, "kg/m^3");

    // nu [m2/s] of a Newtonian fluid (of spheroidMixture: the outer one):
    // the frictional coupling's fluid-side bound (immersedFluidResponse),
    // the wall film's mu; other viscosity models use the inertial bound
    nu_ = 0;
    const word transportModel(transport.get<word>("transportModel"));
    if (transportModel == "Newtonian")
    {
        nu_ = dimensionedScalar("nu", dimViscosity, transport).value();
    }
    else if (transportModel == "spheroidMixture")
    {
        nu_ = dimensionedScalar
        (
            "nu", dimViscosity, transport.subDict(transportModel + "Coeffs")
        ).value();
    }

    const dictionary& dict = props_.dict();
    if (dict.found("viscosityRatio", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'viscosityRatio' of dictionary " << dict.name()
            << " has moved to constant/transportProperties: transportModel"
            << " spheroidMixture; spheroidMixtureCoeffs { nu <outer nu [m2/s]>;"
            << " viscosityRatio <nu_i/nu_o>; } (remove it here; Newtonian"
            << " for a ratio of 1)"
            << exit(FatalIOError);
    }

    // The DPD step: deltaT/nSub, below the stable step (a set's common
    // nSub is at least each body's subSteps())
    deltaT_ = runTime_.deltaTValue();
    nSub_ = nSubFixed_ > 0 ? nSubFixed_ : subSteps(props_, deltaT_);
    const dpd::ModelParameters p0 = props_.modelParameters(-1);
    const dpd::TimeStepEstimate est = dpd::estimateTimeStep(p0);
    const scalar stable = p0.units.timeToSI(est.stable);
    params_ = props_.modelParameters(p0.units.timeToModel(deltaT_/nSub_));

    Info<< nl << dpd::derivedPropertiesTable(params_).c_str() << nl
        << "Fluid step deltaT = " << deltaT_ << " s = " << nSub_
        << " DPD sub-steps of " << deltaT_/nSub_ << " s (stable DPD step "
        << stable << " s)" << nl;
}


void Foam::immersedSpheroid::createModel()
{
    const dictionary& dict = props_.dict();
    const dpd::UnitScaling& units = params_.units;
    const scalar L = units.length();

    // The reference shell with its vertex centroid at the centre
    const vector c(dict.get<vector>("centre", keyType::LITERAL));
    dpd::TriMesh reference = props_.shell();
    const dpd::Vec3 shift =
        dpd::Vec3(c.x(), c.y(), c.z())/L - dpd::centroid(reference.x);
    reference.x.colwise() += shift;

    // The load not attached: the coupling's callback adds it itself
    // (before the coupling force, so that ibm passes it on to the fluid)
    host_.reset
    (
        new spheroidHost
        (
            runTime_, props_, params_, reference, false, {"coupling"}
        )
    );

    const label nv = host_->model().numShell();
    Fc_.setZero(3, nv);
    J_.setZero(3, nv);
    u_.setZero(3, nv);

    if (Pstream::master())
    {
        OStringStream title;
        title
            << "spheroidFoam, case " << runTime_.caseName() << bodyWords().c_str()
            << ": " << nv
            << " shell vertices, " << host_->model().numCore()
            << " core particles,"
            << " deltaT " << deltaT_ << " s = " << nSub_ << " DPD steps, seed "
            << label(props_.options().seed);
        host_->createWriters(title.str(), membraneFluxMeter::columns());
    }

    if (!host_->restart())
    {
        const vector v0
        (
            dict.getOrDefault<vector>("velocity", Zero, keyType::LITERAL)
        );
        if (mag(v0) > 0)
        {
            dpd::SpheroidModel& model = host_->model();
            dpd::Points v = model.velocities();
            v.colwise() += dpd::Vec3(v0.x(), v0.y(), v0.z())/units.velocityToSI(1);
            model.setState
            (
                model.positions(), v, model.forces(), model.stepCount()
            );
        }
        return;
    }

    host_->continueRun(deltaT_/nSub_);
}


Foam::tmp<Foam::pointField> Foam::immersedSpheroid::shellPoints() const
{
    const dpd::Points& x = host_->model().positions();
    const scalar L = params_.units.length();
    tmp<pointField> tX(new pointField(host_->model().numShell()));
    pointField& X = tX.ref();
    forAll(X, i)
    {
        X[i] = point(L*x(0, i), L*x(1, i), L*x(2, i));
    }
    return tX;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedSpheroid::immersedSpheroid(Time& runTime, const fvMesh& mesh)
:
    runTime_(runTime),
    mesh_(mesh),
    props_(runTime, entries()),
    rho_(0),
    deltaT_(0),
    nSub_(1),
    params_(),
    host_(),
    active_(false),
    Fext_(dpd::Vec3::Zero()),
    lastFext_(dpd::Vec3::Zero()),
    Jext_(dpd::Vec3::Zero()),
    inSet_(false),
    nSubFixed_(-1)
{
    construct();
}


Foam::immersedSpheroid::immersedSpheroid
(
    Time& runTime,
    const fvMesh& mesh,
    const dictionary& bodyDict,
    const word& body,
    const label nSubSteps
)
:
    runTime_(runTime),
    mesh_(mesh),
    props_(runTime, bodyDict, body, entries()),
    rho_(0),
    deltaT_(0),
    nSub_(1),
    params_(),
    host_(),
    active_(false),
    Fext_(dpd::Vec3::Zero()),
    lastFext_(dpd::Vec3::Zero()),
    Jext_(dpd::Vec3::Zero()),
    inSet_(true),
    nSubFixed_(nSubSteps)
{
    construct();
}


Foam::immersedSpheroid::~immersedSpheroid()
{}


void Foam::immersedSpheroid::construct()
{
    const dictionary& dict = props_.dict();
    if (!dict.found("centre", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'centre' (x y z) [m], the initial centroid of the shell,"
            << " not found in dictionary " << dict.name()
            << exit(FatalIOError);
    }

    readControls();
    createModel();

    const label nv = host_->model().numShell();
    const pointField X(shellPoints());
    fluxMeter_.reset
    (
        new membraneFluxMeter
        (
            host_->model().positions().leftCols(nv), runTime_.value()
        )
    );

    // Walls first (the clearer message), then the mesh (the stencil refuses
    // markers outside it, naming them)
    const bool withWall = dict.found("wall", keyType::LITERAL);
    if (withWall)
    {
        wall_.reset
        (
            new spheroidWallContact
            (
                mesh_, dict.subDict("wall"), params_, rho_*nu_,
                host_->model().shell().tri, props_.options().seed
            )
        );
        wall_->check(X);
    }
    files_.reset(new immersedSpheroidFiles(runTime_, withWall, props_.body()));

    createCoupling(X);
    startCoupling();
    attachCouplingForce();

    // In parallel each processor computes the core's pairs and the wall
    // contact of its share of the particles, bitwise as one would
    const bool share =
        dict.getOrDefault<bool>("shareDpdWork", true, keyType::LITERAL);
    if (share && Pstream::parRun())
    {
        const dpd::WorkShare ws(pstreamWorkShare());
        host_->model().setWorkShare(ws);
        if (wall_.valid())
        {
            wall_->setWorkShare(ws);
        }
        Info<< "DPD work (core pairs, wall contact) shared among "
            << ws.numRanks << " processors" << nl;
    }

    uSI_.setSize(nv, Zero);
    FfluidSI_.setSize(nv, Zero);
    if (files_->active())
    {
        files_->momentumStart(momentum());
    }
    Info<< endl;
}


std::string Foam::immersedSpheroid::bodyWords() const
{
    return props_.body().empty() ? "" : " of body " + props_.body();
}


// ************************************************************************* //
