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
    Foam::immersedSpheroidFiles

Description
    The per-step data files of an immersed spheroid, under
    postProcessing/spheroid/\<start time\>/ (the master writes, SI):
    momentum.dat (the particles' momentum balance over each fluid step),
    balance.dat (the momentum of fluid and particles, the coupling's force
    on the fluid), wall.dat (the nearest wall, the contacts, the wall
    film) and setup.dat (derived set-up values, written once).

Usage
    \verbatim
    immersedSpheroidFiles files(runTime, withWall);
    files.momentumRow(P, Jfluid, Jext);     // after the DPD sub-steps
    files.balanceRow(Pfluid, Pparticles, F);
    \endverbatim

SourceFiles
    immersedSpheroidFiles.C

\*---------------------------------------------------------------------------*/

#ifndef immersedSpheroidFiles_H
#define immersedSpheroidFiles_H

#include "Time.H"
#include "OFstream.H"
#include "scalarList.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class immersedSpheroidFiles Declaration
\*---------------------------------------------------------------------------*/

class immersedSpheroidFiles
{
    // Private Data

        //- The case's time
        const Time& runTime_;

        //- The body's name in a set (empty: the one spheroid)
        const word body_;

        //- The open files (master only; wall.dat with a wall contact)
        std::unique_ptr<OFstream> momentum_, balance_, wall_;


    // Private Member Functions

        //- Open postProcessing/spheroid/<start>/name with its header
        std::unique_ptr<OFstream> open(const word& name, const string& header)
            const;


public:

    // Constructors

        //- Open the files (master); wall.dat if withWall
        immersedSpheroidFiles
        (
            const Time& runTime,
            const bool withWall,
            const word& body = word::null
        );

        //- No copy construct
        immersedSpheroidFiles(const immersedSpheroidFiles&) = delete;

        //- No copy assignment
        void operator=(const immersedSpheroidFiles&) = delete;


    // Static Member Functions

        //- postProcessing/spheroid/<start time>/name
        static fileName path
        (
            const Time& runTime,
            const word& name,
            const word& body = word::null
        );


    // Member Functions

        //- Does this process write the files (the master)?
        bool active() const
        {
            return bool(momentum_);
        }

        //- momentum.dat, the first row: the momentum P [kg m/s] at the start
        void momentumStart(const vector& P);

        //- momentum.dat: P [kg m/s] after the step, the impulses of the
        //  fluid and of the walls and the load over it [kg m/s]
        void momentumRow
        (
            const vector& P,
            const vector& Jfluid,
            const vector& Jext
        );

        //- balance.dat: fluid and particle momentum [kg m/s], the force on
        //  the fluid [N]
        void balanceRow
        (
            const vector& Pfluid,
            const vector& Pparticles,
            const vector& F
        );

        //- wall.dat: nearest distance [m], vertices in range, the film's
        //  force [N] and the vertices it acts under
        void wallRow
        (
            const scalar distance,
            const label inRange,
            const vector& filmForce,
            const label filmVertices
        );

        //- setup.dat: the fluid-side stiffness Kf and M_f/deltaT [kg/s];
        //  with a wall film its set-up (spheroidWallContact::filmSetup)
        //  and whether it acts on the fluid
        void writeSetup
        (
            const scalar Kf,
            const scalar MfByDeltaT,
            const scalarList& filmSetup,
            const bool filmOnFluid
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
