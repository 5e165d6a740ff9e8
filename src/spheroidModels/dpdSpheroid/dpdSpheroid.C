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

#include "dpdSpheroid.H"
#include "spheroidEntryChecks.H"
#include "checkEntries.H"

#include "derivedProperties.h"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// The entries of Time's controlDict in v1912, and ours
const wordList controlDictEntries
({
    "application", "startFrom", "startTime", "stopAt", "endTime", "deltaT",
    "writeControl", "writeInterval", "purgeWrite", "writeFormat",
    "writePrecision", "writeCompression", "timeFormat", "timePrecision",
    "graphFormat", "runTimeModifiable", "libs", "functions",
    "DebugSwitches", "InfoSwitches", "OptimisationSwitches",
    "DimensionSets", "DimensionedConstants", "profiling",
    "progressInterval"
});

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

dpd::ModelParameters Foam::dpdSpheroid::checkedParameters()
{
    const dictionary& cd = runTime_.controlDict();
    spheroidFoam::checkEntries(cd, controlDictEntries);
    progressInterval_ =
        spheroidFoam::getPositiveOrDefault(cd, "progressInterval", 10, "s");

    // The automatic parameters give the units and the stable step
    const dpd::ModelParameters p0 = props_.modelParameters(-1);
    const dpd::TimeStepEstimate est = dpd::estimateTimeStep(p0);
    const dpd::UnitScaling& u = p0.units;

    const scalar deltaT = runTime_.deltaTValue();
    const scalar stable = u.timeToSI(est.stable);
    const scalar dtModel = u.timeToModel(deltaT);

    if (!(deltaT > 0) || !(dtModel <= est.stable))
    {
        FatalIOErrorInFunction(cd)
            << "Entry 'deltaT' = " << deltaT << " [s] in dictionary "
            << cd.name() << " is above the stable DPD time step " << stable
            << " s (timeStepSafety " << est.safety << " x the explicit limit "
            << u.timeToSI(est.explicitLimit) << " s of the "
            << est.limitingTerm.c_str() << ")." << nl
            << "deltaT is the DPD time step of dpdSpheroidFoam: use"
            << " 0 < deltaT <= " << stable << " s"
            << exit(FatalIOError);
    }

    return props_.modelParameters(dtModel);
}


void Foam::dpdSpheroid::createModel()
{
    const word startName = runTime_.timeName();

    host_.reset
    (
        new spheroidHost
        (
            runTime_, props_, params_, props_.shell(), true, wordList()
        )
    );
    const dpd::SpheroidModel& model = host_->model();

    OStringStream title;
    title
        << "case " << runTime_.caseName() << ": " << model.numShell()
        << " shell vertices, " << model.numCore() << " core particles,"
        << " deltaT " << runTime_.deltaTValue() << " s, seed "
        << label(props_.options().seed);

    host_->createWriters(title.str());

    if (!host_->restart())
    {
        Info<< "Initial state: random core, Maxwell-Boltzmann velocities"
            << " (seed " << label(props_.options().seed) << "), written at t = "
            << startName << nl;
        host_->setReference();
        writeAll();
        spheroidState::markComplete(runTime_);
        return;
    }

    host_->continueRun(runTime_.deltaTValue());
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dpdSpheroid::dpdSpheroid(Time& runTime)
:
    runTime_(runTime),
    props_(runTime),
    params_(),
    host_(),
    lastTime_(0),
    lastTimeIndex_(0),
    outputSteps_(0),
    progressInterval_(10),
    stepStart_(0),
    stepLastReport_(0),
    timeStart_(runTime.value())
{
    params_ = checkedParameters();

    Info<< nl << dpd::derivedPropertiesTable(params_).c_str() << nl
        << "DPD time step = controlDict deltaT = " << runTime_.deltaTValue()
        << " s = " << params_.timeStep << " model time units" << nl;

    createModel();

    if (props_.outputInterval() > 0)
    {
        outputSteps_ = std::max<std::uint64_t>
        (
            1,
            std::llround(props_.outputInterval()/runTime_.deltaTValue())
        );
        Info<< "Rows of spheroid.dat every " << label(outputSteps_)
            << " DPD steps (" << outputSteps_*runTime_.deltaTValue()
            << " s) and at the write times" << nl;
    }

    stepStart_ = stepLastReport_ = host_->model().stepCount();
    wallStart_ = wallLastReport_ = clock::now();
    Info<< endl;
}


Foam::dpdSpheroid::~dpdSpheroid()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dpdSpheroid::advance()
{
    // The state before the step, for a failure (a copy of 3 x 3N doubles,
    // ~1 % of a step)
    host_->saveStep();
    lastTime_ = runTime_.value() - runTime_.deltaTValue();
    lastTimeIndex_ = runTime_.timeIndex() - 1;

    try
    {
        host_->model().step();
    }
    catch (const dpd::InstabilityError& err)
    {
        const word failedAt = runTime_.timeName();
        const word lastGood = writeLastGood();

        FatalErrorInFunction
            << "The DPD spheroid became unstable in the step to t = "
            << failedAt << " s (step " << label(host_->savedStepCount() + 1)
            << "):" << nl
            << "    " << err.what() << nl
            << "The last good state, t = " << lastGood << " s (step "
            << label(host_->savedStepCount()) << "), is written to "
            << runTime_.path()/lastGood/spheroidState::dirName << nl
            << "Reduce deltaT or the load, or check the parameters; the run"
            << " can continue from that state (startFrom latestTime)"
            << exit(FatalError);
    }
}


// ************************************************************************* //
