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

#include "spheroidContinuation.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::spheroidState Foam::captureState
(
    const Time& runTime,
    const dpd::SpheroidModel& model,
    const spheroidDataWriter* data,
    const scalar dt
)
{
    spheroidState s;
    s.x = model.positions();
    s.v = model.velocities();
    s.f = model.forces();
    s.step = model.stepCount();
    s.seed = model.seed();
    s.prestress = model.parameters().prestress;
    s.time = runTime.value();
    s.deltaT = dt;
    s.numShell = model.numShell();
    s.numCore = model.numCore();
    if (data)
    {
        const dpd::OutlineStrainTracker& t = data->tracker();
        const auto& seg = t.referenceSegmentLengths();
        const auto& chord = t.referenceChordLengths();
        s.referenceSegments = scalarList(seg.begin(), seg.end());
        s.referenceChords = scalarList(chord.begin(), chord.end());
        s.referencePerimeter = t.referencePerimeter();
    }
    return s;
}


Foam::spheroidState Foam::continueFromState
(
    const Time& runTime,
    const dictionary& dict,
    const std::uint64_t seed,
    const scalar prestress,
    const scalar dt,
    dpd::SpheroidModel& model,
    spheroidDataWriter* data,
    const word& body
)
{
    const word startName = runTime.timeName();
    const fileName stateDir =
        runTime.path()/startName/spheroidState::bodyDir(body);

    spheroidState s;
    s.read(runTime, startName, body);
    if (s.seed != seed)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'seed' = " << label(seed) << " in dictionary "
            << dict.name() << " differs from the seed " << label(s.seed)
            << " of the state in " << stateDir << ": the continued run would"
            << " not be the one that was started. Use seed " << label(s.seed)
            << ", or start a new run" << exit(FatalIOError);
    }
    s.checkPrestress(dict, prestress, stateDir);
    if (mag(s.deltaT - dt) > 1e-12*s.deltaT)
    {
        WarningInFunction
            << "The DPD step " << dt << " s differs from the " << s.deltaT
            << " s of the state in " << stateDir << ": the run continues,"
            << " but not as the uninterrupted run" << nl;
    }
    if (mag(s.time - runTime.value()) > 0.5*runTime.deltaTValue())
    {
        WarningInFunction
            << "The state in " << stateDir << " is for t = " << s.time
            << " s, not the start time " << runTime.value() << " s" << nl;
    }

    try
    {
        model.setState(s.x, s.v, s.f, s.step);
    }
    // An unusable state, or one whose first force evaluation is unstable
    catch (const std::exception& err)
    {
        FatalErrorInFunction
            << "The state in " << stateDir << " cannot continue the spheroid"
            << " of " << dict.name() << ": " << err.what() << exit(FatalError);
    }
    if (data)
    {
        data->setReference
        (
            s.referenceSegments, s.referenceChords, s.referencePerimeter
        );
    }
    Info<< "Continuing the spheroid from the state at t = " << startName
        << " s (DPD step " << label(s.step) << ") in " << stateDir << nl;
    return s;
}


void Foam::checkWritableState
(
    const Time& runTime,
    const dpd::SpheroidModel& model
)
{
    const int leaked = model.countLeakedCore();
    if (leaked > 0)
    {
        FatalErrorInFunction
            << leaked << " of the " << model.numCore() << " core particles"
            << " are outside the shell at t = " << runTime.timeName()
            << " s (exact winding-number test): the core has leaked" << nl
            << "The state at this time is not written; the last written time"
            << " holds the last good state. Reduce deltaT or the load, or"
            << " raise the core's penaltyStrength"
            << exit(FatalError);
    }
    if (!model.positions().allFinite() || !model.forces().allFinite())
    {
        FatalErrorInFunction
            << "A position or force of the DPD spheroid is not finite at t = "
            << runTime.timeName() << " s; the last written time holds the"
            << " last good state"
            << exit(FatalError);
    }
}


// ************************************************************************* //
