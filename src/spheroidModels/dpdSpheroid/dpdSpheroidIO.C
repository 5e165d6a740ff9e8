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

#include <cmath>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// "1 h 02 min", "3 min 05 s", "12 s"
std::string wallTime(const double seconds)
{
    const long s = std::lround(std::max(0.0, seconds));
    char buf[64];
    if (s >= 3600)
    {
        std::snprintf(buf, sizeof buf, "%ld h %02ld min", s/3600, (s % 3600)/60);
    }
    else if (s >= 60)
    {
        std::snprintf(buf, sizeof buf, "%ld min %02ld s", s/60, s % 60);
    }
    else
    {
        std::snprintf(buf, sizeof buf, "%ld s", s);
    }
    return buf;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::dpdSpheroid::writeAll()
{
    host_->writeState(runTime_.deltaTValue());
    host_->writeOutputs();
}


Foam::word Foam::dpdSpheroid::writeLastGood()
{
    // regIOobject writes to the current time: step the clock back
    runTime_.setTime(lastTime_, lastTimeIndex_);

    host_->savedState(lastTime_, runTime_.deltaTValue())
        .write(runTime_, params_.units);

    // uniform/time with the exact time value, for startFrom latestTime
    runTime_.writeNow();
    spheroidState::markComplete(runTime_);

    return runTime_.timeName();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dpdSpheroid::write()
{
    if (!runTime_.writeTime())
    {
        // The step count runs from t = 0: a restart keeps the rhythm
        if (outputSteps_ > 0 && model().stepCount() % outputSteps_ == 0)
        {
            host_->writeRow();
        }
        return;
    }

    host_->checkWritable();
    writeAll();

    // After runTime.write() (the solver's order): the time's last file
    spheroidState::markComplete(runTime_);
}


void Foam::dpdSpheroid::report()
{
    const clock::time_point now = clock::now();
    const double sinceLast =
        std::chrono::duration<double>(now - wallLastReport_).count();
    const bool last =
        runTime_.value() >= runTime_.endTime().value() - 0.5*runTime_.deltaTValue();

    if (sinceLast < progressInterval_ && !last)
    {
        return;
    }

    const std::uint64_t step = model().stepCount();
    const double total = std::chrono::duration<double>(now - wallStart_).count();
    const double rateNow = sinceLast > 0 ? (step - stepLastReport_)/sinceLast : 0;
    const double rateMean = total > 0 ? (step - stepStart_)/total : 0;

    const scalar t = runTime_.value();
    const scalar tEnd = runTime_.endTime().value();
    const scalar span = tEnd - timeStart_;
    const scalar done = span > 0 ? 100*(t - timeStart_)/span : 100;
    const scalar stepsLeft = max(scalar(0), (tEnd - t)/runTime_.deltaTValue());

    Info<< "dpdSpheroid: t = " << t << " s (" << label(std::floor(done))
        << " %), step " << label(step) << ", "
        << label(std::lround(rateNow)) << " steps/s ("
        << rateNow*runTime_.deltaTValue() << " s simulated per wall-clock s), "
        << (last ? "done" : "expected to finish in " + wallTime(stepsLeft/max(rateMean, 1e-30)))
            .c_str()
        << endl;

    wallLastReport_ = now;
    stepLastReport_ = step;
}


void Foam::dpdSpheroid::summary() const
{
    const double total =
        std::chrono::duration<double>(clock::now() - wallStart_).count();
    const std::uint64_t steps = model().stepCount() - stepStart_;

    Info<< "dpdSpheroid: " << label(steps) << " DPD steps in "
        << wallTime(total).c_str() << " of wall-clock time ("
        << label(std::lround(total > 0 ? steps/total : 0)) << " steps/s, "
        << model().numShell() << " shell vertices + " << model().numCore()
        << " core particles)" << endl;
}


// ************************************************************************* //
