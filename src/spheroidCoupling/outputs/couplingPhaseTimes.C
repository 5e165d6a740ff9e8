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

#include "couplingPhaseTimes.H"
#include "OFstream.H"
#include "Tuple2.H"
#include "Pstream.H"

#include <ctime>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::couplingPhaseTimes::couplingPhaseTimes()
:
    last_(0),
    interpolation(0),
    dpdSubSteps(0),
    spreading(0),
    wallClock(0),
    nSteps(0)
{}


// * * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * //

Foam::scalar Foam::couplingPhaseTimes::cpuSeconds()
{
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9*ts.tv_nsec;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::couplingPhaseTimes::summary
(
    const scalar cpuPU,
    const dpd::SpheroidModel& model,
    const label nSub,
    const fileName& file
) const
{
    const scalar n = max(nSteps, label(1));
    const scalar total = cpuPU + interpolation + dpdSubSteps + spreading;
    const scalar share = 100/max(total, VSMALL);

    // The DPD phases (shares of their summed clock time, applied to the
    // sub-steps' CPU time)
    const dpd::StepTimes& st = model.stepTimes();
    const scalar dpdClock =
        st.shell + st.corePairs + st.pairExchange + st.bounceBack
      + st.external + st.integrator;
    const scalar dpdScale = dpdSubSteps/max(dpdClock, VSMALL);
    const List<Tuple2<word, scalar>> phases
    ({
        {"pressureVelocity", cpuPU},
        {"interpolation", interpolation},
        {"spreading", spreading},
        {"dpdSubSteps", dpdSubSteps},
        {"dpdShell", dpdScale*st.shell},
        {"dpdCorePairsAndContainment", dpdScale*st.corePairs},
        {"dpdCorePairsExchange", dpdScale*st.pairExchange},
        {"dpdBounceBack", dpdScale*st.bounceBack},
        {"dpdWallContact", dpdScale*wallClock},
        {"dpdLoadAndCoupling", dpdScale*(st.external - wallClock)},
        {"dpdIntegrator", dpdScale*st.integrator}
    });

    Info<< nl << "spheroidFoam CPU time per fluid step (" << nSteps
        << " steps, " << nSub << " DPD sub-steps each, " << model.numShell()
        << " shell vertices + " << model.numCore() << " core):" << nl;
    for (const auto& p : phases)
    {
        Info<< "    " << p.first() << ": " << p.second()/n << " s ("
            << share*p.second() << " %)" << nl;
    }
    Info<< "    coupling + DPD share: "
        << share*(interpolation + spreading + dpdSubSteps) << " %" << nl
        << endl;

    if (Pstream::master())
    {
        OFstream os(file);
        os  << "# profile.dat: CPU time of the master per fluid step, by"
            << " phase (" << nSteps << " steps, " << nSub << " DPD"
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
