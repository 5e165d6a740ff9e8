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
    Foam::spheroidState

Description
    The full state of the DPD spheroid in a time directory, so that a run
    started from that time (startFrom latestTime) continues EXACTLY as the
    uninterrupted run would have (the random numbers of the core are
    counter-based: they need only the seed and the step count).

    Files in \<time\>/spheroid/:
    \table
        File        | Type          | Content
        positions   | vectorIOField | x of the shell vertices, then the core particles
        velocities  | vectorIOField | v, same order
        forces      | vectorIOField | f of the last force evaluation, same order
        state       | IOdictionary  | step, seed, prestress, time, deltaT,
                                      particle counts, the model units in SI,
                                      the reference outline lengths of the
                                      strain camera
        complete    | marker        | written last, after the time's fluid
                                      fields and every spheroid file
    \endtable

    Completeness: the owner writes \c complete (markComplete) once every
    file of the time is on disk, under a temporary name renamed into place
    (rename(2) is atomic). A run killed at any moment, SIGKILL included,
    leaves each time either complete or without the marker; a start from a
    time without it is refused (continues), naming the last complete time.

    Units: positions, velocities and forces are in MODEL units (one model
    unit of each is stated in the file header's note and in \c state as
    lengthUnit [m], velocityUnit [m/s], forceUnit [N]). A conversion to SI
    and back is not exact in floating point (x L / L != x for some x), and
    an exact restart needs the bits; the SI values are in the VTK output.
    The fields are written with 17 significant digits (whatever the
    controlDict's writePrecision), which round-trips a double, or in binary
    if writeFormat is binary.

SourceFiles
    spheroidState.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidState_H
#define spheroidState_H

#include "types.h"
#include "unitScaling.h"

#include "Time.H"
#include "scalarList.H"

#include <cstdint>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class spheroidState Declaration
\*---------------------------------------------------------------------------*/

class spheroidState
{
public:

    // Public Data

        //- Positions, velocities, forces (3 x N, model units)
        dpd::Points x, v, f;

        //- Step count of the model
        std::uint64_t step = 0;

        //- Random seed
        std::uint64_t seed = 0;

        //- Prestress alpha of the run (src/dpdCore/prestress.h): the model
        //  rebuilds its elastic references from it, so a continued run
        //  must use the same (a state without the entry: 0)
        scalar prestress = 0;

        //- Physical time [s] and the DPD time step [s] of the run
        scalar time = 0, deltaT = 0;

        //- Shell vertices and core particles
        label numShell = 0, numCore = 0;

        //- Reference outline of the strain camera: segment and chord
        //  lengths [model length] and perimeter
        scalarList referenceSegments, referenceChords;
        scalar referencePerimeter = 0;


    // Static Data

        //- Sub-directory of a time directory that holds the state (and
        //  the marker of a complete write)
        static const word dirName;

        //- Name of the marker of a complete write
        static const word markerName;


    // Static Member Functions

        //- Where a body's files are in a time directory: spheroid/, or
        //  spheroid/\<body\>/ for a named body of a set
        static fileName bodyDir(const word& body);

        //- Is there a complete state of the body in the time directory
        //  timeName?
        static bool found
        (
            const Time& runTime,
            const word& timeName,
            const word& body = word::null
        );

        //- Mark the current time of runTime complete on this processor:
        //  call after the fluid fields and the spheroid's files are written
        static void markComplete(const Time& runTime);

        //- Whether a run continues a spheroid from its start time: true if
        //  that time holds a complete state (positions, velocities, forces,
        //  state, the owner's extra files and the marker) on every
        //  processor, false if no other time of the case holds spheroid
        //  files (a fresh spheroid; a first write cut short at the start
        //  time is replaced). A FatalError
        //  if the start time lacks it, or part of it, while the case has a
        //  spheroid's history (a write cut short, a file deleted): it names
        //  what is missing and the last complete time, and nothing is
        //  written. A FatalError too if a serial run starts at a time
        //  whose state is only in processor0/ (a reconstructed parallel
        //  case). Collective: every processor calls it and they agree.
        //- bodies: the named bodies of a set, each with its own files (none:
        //  the one spheroid)
        static bool continues
        (
            const Time& runTime,
            const wordList& extraFiles = wordList(),
            const wordList& bodies = wordList()
        );


    // Member Functions

        //- Write to \<timeName\>/bodyDir(body)/ (timeName must be the
        //  current time of runTime: regIOobject writes there)
        void write
        (
            const Time& runTime,
            const dpd::UnitScaling& units,
            const word& body = word::null
        ) const;

        //- Read from \<timeName\>/bodyDir(body)/
        void read
        (
            const Time& runTime,
            const word& timeName,
            const word& body = word::null
        );

        //- FatalIOError on dict (spheroidProperties) unless its prestress
        //  alpha is the one of this state, read from stateDir
        void checkPrestress
        (
            const dictionary& dict,
            const scalar alpha,
            const fileName& stateDir
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
