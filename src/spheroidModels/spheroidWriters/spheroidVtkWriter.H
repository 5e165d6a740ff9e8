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
    Foam::spheroidVtkWriter

Description
    The shell as VTK polydata (XML .vtp, ASCII) at every write time,
    VTK/spheroid_\<step\>.vtp, and the JSON file VTK/spheroid.vtp.series
    that lists them with their times, so that ParaView opens the series as
    one animated data set. On a restart the entries of the series up to the
    start time are kept and newer ones dropped.

    Data, all SI:
    \table
        Name         | Kind  | Meaning                                  | Unit
        displacement | point | x - x_reference                          | m
        velocity     | point | vertex velocity                          | m/s
        force        | point | total force of the last evaluation       | N
        loadForce    | point | the external load's part of it           | N
        arealStrain  | cell  | A/A_reference - 1 of each triangle       | -
        TimeValue    | field | time                                     | s
    \endtable

SourceFiles
    spheroidVtkWriter.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidVtkWriter_H
#define spheroidVtkWriter_H

#include "spheroidModel.h"
#include "spheroidLoad.H"

#include "Time.H"
#include "faceList.H"
#include "pointField.H"
#include "foamVtkSeriesWriter.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class spheroidVtkWriter Declaration
\*---------------------------------------------------------------------------*/

class spheroidVtkWriter
{
    // Private Data

        //- Output directory, case/VTK
        const fileName dir_;

        //- The triangles
        faceList faces_;

        //- Reference vertex positions [model length]
        const dpd::Points reference_;

        //- Reference triangle areas [model area]
        scalarField referenceArea_;

        //- The series
        vtk::seriesWriter series_;


public:

    // Constructors

        //- Construct for the reference shell (model units); on a restart
        //  (startTime > 0) read the existing series up to the start time.
        //  A named body of a set writes to VTK/\<body\>/
        spheroidVtkWriter
        (
            const Time& runTime,
            const dpd::TriMesh& reference,
            const bool restart,
            const word& body = word::null
        );


    // Member Functions

        //- Write the shell of model at the time of runTime; load (may be
        //  null) gives the loadForce field
        void write
        (
            const Time& runTime,
            const dpd::SpheroidModel& model,
            spheroidLoad& load
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
