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
    Foam::spheroidLoads::compression

Description
    The paper's compression (sec. 2.7): "a constant compressive force of
    2000 pN is applied from X and Y directions, while the sphere is free to
    elongate in the Z direction". A total force F acts on each of four
    patches, the fraction contactFraction of the vertices currently farthest
    along +X, -X, +Y and -Y from the centroid, pushing them towards the
    centre and shared equally by the patch's vertices (dpd::compressionLoad,
    src/dpdCore/patchLoad.h):

    \f[
        \vec{f}_i = -F \, \vec{e}_s / n_{patch}
        \quad \text{for every vertex } i \text{ of side } s
    \f]

    The patches follow the shape (they are chosen anew at every force
    evaluation), which is what a frictionless contact does; a push on fixed
    material patches is unstable (the shell turns under it, see patchLoad.h).
    The four forces sum to zero.

    contactFraction: the paper does not give the contact area. The default
    0.05 (97 of the 1940 vertices per side, a cap of half-angle 26 degrees,
    0.44 D0 across) spreads F over the spot a flat wall would touch at an
    indentation of 0.1 R: well above the mesh scale (a few vertices would
    be a point load, which dents the shell locally instead of squeezing it)
    and small enough that the four patches, 90 degrees apart, cannot
    overlap (contactFraction <= 0.125: caps of half-angle <= 41 degrees;
    the core itself allows up to 0.5).

Usage
    \verbatim
    load
    {
        type            compression;
        force           2e-9;       // [N] on each of the four sides
        contactFraction 0.05;
    }
    \endverbatim

    \table
        Property        | Description                         | Required | Default
        type            | compression                         | yes |
        force           | F [N] on each side, (0, 1]          | yes |
        contactFraction | fraction of the vertices per side, (0, 0.125] | no | 0.05
    \endtable

SourceFiles
    compression.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidLoadsCompression_H
#define spheroidLoadsCompression_H

#include "spheroidLoad.H"
#include "patchLoad.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidLoads
{

/*---------------------------------------------------------------------------*\
                         Class compression Declaration
\*---------------------------------------------------------------------------*/

class compression
:
    public spheroidLoad
{
    // Private Data

        //- Force on each side [N]
        const scalar force_;

        //- Fraction of the vertices per side
        const scalar contactFraction_;

        //- The load of the core, model units
        dpd::PatchLoad load_;


public:

    //- Runtime type information
    TypeName("compression");


    // Constructors

        //- Construct from the load dictionary
        explicit compression(const dictionary& dict);


    //- Destructor
    virtual ~compression() = default;


    // Member Functions

        //- Build the four following patches on the reference shell
        virtual void setUp
        (
            const dpd::Points& referenceShell,
            const dpd::UnitScaling& units
        );

        //- Add the four forces
        virtual void addForce
        (
            const dpd::Points& x,
            const label nShell,
            dpd::Points& f
        );

        //- One line for the log
        virtual string description() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace spheroidLoads
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
