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

Class
    Foam::dpdSpheroid

Description
    The DPD spheroid of a case: constant/spheroidProperties read and
    checked, the dpd::SpheroidModel built on the reference shell, the load
    attached, the state read from the start time (a restart) or written there
    (a fresh start), and the outputs at every write time. An application
    advances it one DPD step per time step of its Time object.

    Time step: controlDict's deltaT [s] IS the DPD time step (one
    velocity-Verlet step per time step, dt_model = deltaT/tau exactly, tau
    the model time unit). It must not exceed the stable step of the model
    (dpd::estimateTimeStep: timeStepSafety x the explicit limit of the
    stiffest term); a larger deltaT is a FatalIOError on controlDict naming
    both values. The derived-properties table printed at start-up gives the
    stable step and the number of steps per physical second. A deltaT that
    divides the write interval gives round time-directory names (the
    paper's case: 6.25e-5 s = 1/16000 s for a stable step of 7.0e-5 s).

    Restart: if the start time has \<time\>/spheroid/state, the state is
    read and the run continues exactly (same bits as the uninterrupted run,
    for the same deltaT and seed); otherwise the initial state is built
    (random core, Maxwell-Boltzmann velocities from the seed) and written,
    with the outputs, at the start time. The seed of the state must be the
    dictionary's (FatalIOError otherwise); a changed deltaT is allowed with
    a warning (the continuation is then not the uninterrupted run).

    Failures: dpd::InstabilityError (NaN, a spring stretched past lmax) or a
    core particle found outside the shell at a write time stop the run with
    a FatalError; for an instability the state before the failed step is
    written first, as a time directory (the message names it), so the run
    can be inspected or continued with a smaller deltaT.

    Progress: a line every progressInterval seconds of wall-clock time
    (controlDict, default 10): simulated time, percentage, steps per
    second, the simulated time per wall-clock second and the expected
    wall-clock time to the end.

Usage
    controlDict entries read here besides Time's own:
    \table
        Property          | Description                       | Required | Default
        progressInterval  | wall-clock seconds between progress lines | no | 10
    \endtable
    Unknown controlDict entries are a FatalIOError (checkEntries).

SourceFiles
    dpdSpheroid.C
    dpdSpheroidIO.C

\*---------------------------------------------------------------------------*/

#ifndef dpdSpheroid_H
#define dpdSpheroid_H

#include "spheroidHost.H"

#include "Time.H"
#include "autoPtr.H"

#include <chrono>
#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class dpdSpheroid Declaration
\*---------------------------------------------------------------------------*/

class dpdSpheroid
{
    // Private Types

        using clock = std::chrono::steady_clock;


    // Private Data

        //- The case's time
        Time& runTime_;

        //- constant/spheroidProperties
        spheroidProperties props_;

        //- Model parameters (model units), time step = deltaT
        dpd::ModelParameters params_;

        //- The model with its load, writers and restart (spheroidHost)
        std::unique_ptr<spheroidHost> host_;

        //- The time before the current step (for a failure)
        scalar lastTime_;
        label lastTimeIndex_;

        //- DPD steps between rows of spheroid.dat (0: write times only)
        std::uint64_t outputSteps_;

        //- Progress reporting
        scalar progressInterval_;
        clock::time_point wallStart_, wallLastReport_;
        std::uint64_t stepStart_, stepLastReport_;
        scalar timeStart_;


    // Private Member Functions

        //- Check the controlDict's entries and deltaT; the parameters
        dpd::ModelParameters checkedParameters();

        //- Build the model: fresh (written at the start time) or restarted
        void createModel();

        //- Write the state and the outputs at the current time
        void writeAll();

        //- Write the last good state as a time directory; its name
        word writeLastGood();


public:

    // Constructors

        //- Construct for the case of runTime
        explicit dpdSpheroid(Time& runTime);

        //- No copy construct
        dpdSpheroid(const dpdSpheroid&) = delete;

        //- No copy assignment
        void operator=(const dpdSpheroid&) = delete;


    //- Destructor
    ~dpdSpheroid();


    // Member Functions

        //- The model
        const dpd::SpheroidModel& model() const
        {
            return host_->model();
        }

        //- Advance the model by one DPD step (the time step of runTime)
        void advance();

        //- Write the state and outputs if runTime is at a write time, a
        //  row of spheroid.dat if at an output interval
        void write();

        //- Print a progress line if progressInterval has passed
        void report();

        //- Print the end-of-run summary
        void summary() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
