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
    Foam::spheroidDataWriter

Description
    The spheroid's observables at every write time, in SI, under
    postProcessing/spheroid/\<startTime\>/ (a new directory for each start
    time, as OpenFOAM's function objects do):

    - spheroid.dat: one row per write time; its header names every column
      and its unit: time; vertex centroid; extents along X, Y, Z; surface
      area; enclosed volume; the energies by term (in-plane law, bending,
      global and local area, volume, core pairs, kinetic energy of shell and
      core); the camera strain of the paper (sec. 3): mean of the segment
      strains, perimeter strain, mean chord strain, perimeter and area of
      the outline; the numPoints segment strains; the load's observables.
    - outline/\<time\>.dat: the silhouette seen by the strain camera
      (gnuplot index 0, closed polygon, image coordinates u v [m]) and its
      numPoints points with the strain of the segment that starts at each
      (index 1) - the paper's Fig. 5.
    - shape/\<time\>.dat: the silhouettes in the X-Z plane (looking along
      Y; columns x z [m], index 0) and in the Y-Z plane (looking along X;
      y z [m], index 1) - the paper's Fig. 7.

    The camera strain (dpd::OutlineStrainTracker, outlineStrain.h): points
    at fixed polar angles about the outline's area centroid, segment k the
    outline arc from point k to k+1, strain e_k = L_k/L_k(t=0) - 1. The
    reference is the outline of the first frame of the run (t = 0); a
    restart takes it from the saved state.

SourceFiles
    spheroidDataWriter.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidDataWriter_H
#define spheroidDataWriter_H

#include "spheroidModel.h"
#include "silhouette.h"
#include "outlineStrain.h"
#include "spheroidLoad.H"

#include "Time.H"
#include "OFstream.H"
#include "autoPtr.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class spheroidDataWriter Declaration
\*---------------------------------------------------------------------------*/

class spheroidDataWriter
{
    // Private Data

        //- postProcessing/spheroid/<startTime>
        const fileName dir_;

        //- The strain camera
        const dpd::Camera camera_;

        //- The ten-point strain
        dpd::OutlineStrainTracker tracker_;

        //- Descriptions of the owner's extra columns (appended)
        const List<string> extraColumns_;

        //- spheroid.dat
        autoPtr<OFstream> dat_;


    // Private Member Functions

        //- Write the header of spheroid.dat
        void writeHeader(const spheroidLoad& load, const string& title);

        //- Write outline/<time>.dat
        void writeOutline
        (
            const word& timeName,
            const dpd::Polygon2& outline,
            const dpd::OutlineStrain& strain,
            const scalar lengthUnit
        ) const;

        //- Write shape/<time>.dat
        void writeShape
        (
            const word& timeName,
            const dpd::TriMesh& shell,
            const dpd::MeshTopology& topology,
            const scalar lengthUnit
        ) const;


public:

    // Constructors

        //- Open postProcessing/spheroid/<startTime>/spheroid.dat; the
        //  owner's extra columns, "name [unit]  (what)", come last
        spheroidDataWriter
        (
            const Time& runTime,
            const dpd::Camera& camera,
            const label numPoints,
            const spheroidLoad& load,
            const string& title,
            const List<string>& extraColumns = List<string>(),
            const word& body = word::null
        );


    // Static Member Functions

        //- postProcessing/spheroid/<start time>: the directory of a
        //  spheroid's outputs (spheroid.dat and its hosts' files); of a
        //  named body of a set, postProcessing/spheroid/<body>/<start time>
        static fileName outputDir
        (
            const Time& runTime,
            const word& body = word::null
        );


    // Member Functions

        //- Reference outline from the shell (a fresh start)
        void setReference
        (
            const dpd::TriMesh& shell,
            const dpd::MeshTopology& topology
        );

        //- Reference lengths saved in a state (a restart), model lengths
        void setReference
        (
            const scalarList& segments,
            const scalarList& chords,
            const scalar perimeter
        );

        //- The tracker (its reference lengths go into the state)
        const dpd::OutlineStrainTracker& tracker() const
        {
            return tracker_;
        }

        //- Append a row for the current time and write the outline files;
        //  extra: the values of the extra columns
        void write
        (
            const Time& runTime,
            const dpd::SpheroidModel& model,
            const spheroidLoad& load,
            const scalarList& extra = scalarList()
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
