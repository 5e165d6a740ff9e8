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
    Foam::membraneFluxMeter

Description
    The fluid's flux through the closed membrane of an immersed spheroid
    between two rows of spheroid.dat: the flux of u - v through the half of
    the shell that faces the flow (u the fluid velocity at the vertices,
    averaged over the interval by the trapezoidal rule and freed of its net
    flux through the shell, netFlux.h; v the vertices' mean velocity), and
    the rate of change dV/dt of the enclosed volume (the net leak).

Usage
    \verbatim
    membraneFluxMeter meter(shellPositions, t);
    meter.addStep(u);                       // u^n at the vertices [m/s]
    scalarList q(meter.fluxes(model, units, uNow, t));  // [m^3/s] each
    \endverbatim

SourceFiles
    membraneFluxMeter.C

\*---------------------------------------------------------------------------*/

#ifndef membraneFluxMeter_H
#define membraneFluxMeter_H

#include "vectorField.H"
#include "scalarList.H"
#include "stringList.H"

#include "spheroidModel.h"
#include "unitScaling.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class membraneFluxMeter Declaration
\*---------------------------------------------------------------------------*/

class membraneFluxMeter
{
    // Private Data

        //- The shell vertices [model] and the time [s] at the last row
        dpd::Points rowX_;
        scalar rowTime_;

        //- The sum of u^n at the vertices over the steps since [m/s], its
        //  first term, and the count
        vectorField rowUSum_, rowU0_;
        label rowSteps_;


public:

    // Constructors

        //- Start the first interval at shell vertices x [model], time t [s]
        membraneFluxMeter(const dpd::Points& x, const scalar t);


    // Static Member Functions

        //- The descriptions of the two columns of spheroid.dat
        static List<string> columns();


    // Member Functions

        //- One fluid step of the interval: u^n at the vertices [m/s]
        void addStep(const vectorField& u);

        //- Through-flux and volume rate [m^3/s] since the last row, with
        //  uNow [m/s] the fluid velocity at the vertices now; starts the
        //  next interval at time t [s]
        scalarList fluxes
        (
            const dpd::SpheroidModel& model,
            const dpd::UnitScaling& units,
            vectorField uNow,
            const scalar t
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
