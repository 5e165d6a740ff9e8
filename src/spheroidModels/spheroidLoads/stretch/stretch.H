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
    Foam::spheroidLoads::stretch

Description
    Optical-tweezers stretching (Mills et al. 2004; Fedosov et al. 2010):
    two patches at the ends of an axis, the fraction contactFraction of the
    vertices farthest along +axis and -axis on the reference shell, pulled
    apart with a total force F each along the fixed axis, shared equally by
    the patch's vertices (dpd::stretchLoad, src/dpdCore/patchLoad.h). A pull
    along a fixed axis is stable: a tilted shell is turned back.

    contactFraction: default 0.02, the bead contact of the DPD studies of
    Mills' experiment (2-5 % of the vertices at each end,
    reference-data/mills2004-rbc-stretching.dat; the core's
    rbcStretching uses 0.02).

Usage
    \verbatim
    load
    {
        type            stretch;
        force           100e-12;    // [N] on each end
        axis            (1 0 0);
        contactFraction 0.02;
    }
    \endverbatim

    \table
        Property        | Description                          | Required | Default
        type            | stretch                              | yes |
        force           | F [N] on each end, (0, 1]            | yes |
        axis            | the load axis (non-zero)             | no  | (1 0 0)
        contactFraction | fraction of the vertices per end, (0, 0.5] | no | 0.02
    \endtable

SourceFiles
    stretch.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidLoadsStretch_H
#define spheroidLoadsStretch_H

#include "twoPatchLoad.H"
#include "patchLoad.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidLoads
{

/*---------------------------------------------------------------------------*\
                           Class stretch Declaration
\*---------------------------------------------------------------------------*/

class stretch
:
    public twoPatchLoad
{
    // Private Data

        //- The load of the core, model units
        dpd::PatchLoad load_;


public:

    //- Runtime type information
    TypeName("stretch");


    // Constructors

        //- Construct from the load dictionary
        explicit stretch(const dictionary& dict);


    //- Destructor
    virtual ~stretch() = default;


    // Member Functions

        //- Choose the patches and build the core's load
        virtual void setUp
        (
            const dpd::Points& referenceShell,
            const dpd::UnitScaling& units
        );

        //- Add the two pulls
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
