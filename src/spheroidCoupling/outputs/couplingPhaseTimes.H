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
    Foam::couplingPhaseTimes

Description
    CPU time of the coupling's phases per fluid step of spheroidFoam: the
    interpolation (with the stencil), the DPD sub-steps, split by the
    model's own step timers (shell, core pairs, bounce-back, wall contact,
    load and coupling, integrator), and the spreading; with the solver's
    pressure-velocity time, printed at the end of the run and written to
    postProcessing/spheroid/\<start\>/profile.dat.

Usage
    \verbatim
    couplingPhaseTimes times;
    times.startStep();  ...  times.interpolation += times.lap();
    times.summary(cpuPU, model, nSub, file);
    \endverbatim

SourceFiles
    couplingPhaseTimes.C

\*---------------------------------------------------------------------------*/

#ifndef couplingPhaseTimes_H
#define couplingPhaseTimes_H

#include "fileName.H"
#include "scalar.H"
#include "label.H"
#include "spheroidModel.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                     Class couplingPhaseTimes Declaration
\*---------------------------------------------------------------------------*/

class couplingPhaseTimes
{
    // Private Data

        //- CPU time at the last lap [s]
        scalar last_;


public:

    // Public Data

        //- CPU time [s]: interpolation (+ stencil), DPD sub-steps, spreading
        scalar interpolation, dpdSubSteps, spreading;

        //- Steady-clock time [s] of the wall contact in the DPD sub-steps
        //  (a part of the model's external phase, dpd::StepTimes)
        scalar wallClock;

        //- Fluid steps timed
        label nSteps;


    // Constructors

        //- All zero
        couplingPhaseTimes();


    // Static Member Functions

        //- CPU time of this process [s], ns resolution (cpuTime ticks at
        //  10 ms, too coarse for the phases of one step)
        static scalar cpuSeconds();


    // Member Functions

        //- Start timing a step
        void startStep()
        {
            last_ = cpuSeconds();
        }

        //- CPU time since the last lap or startStep [s]
        scalar lap()
        {
            const scalar t = cpuSeconds(), dt = t - last_;
            last_ = t;
            return dt;
        }

        //- Print the time per fluid step of each phase, with that of the
        //  pressure-velocity solution cpuPU [s, total], for the model with
        //  nSub sub-steps per fluid step; the master writes them to file
        void summary
        (
            const scalar cpuPU,
            const dpd::SpheroidModel& model,
            const label nSub,
            const fileName& file
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
