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
    Foam::spheroidLoads::twoPatchLoad

Description
    Common part of the loads on two opposite patches at the ends of an axis
    (poles, stretch): the entries, the choice of the patches on the
    reference shell (the fraction contactFraction of the vertices farthest
    along +axis and -axis from the centroid, dpd::extremeVertices; without
    contactFraction a single vertex at each end, a point load) and the
    observables written to spheroid.dat:

    \table
        Column             | Meaning                                  | Unit
        poleDistance       | distance between the patches' centroids  | m
        axialLength        | extent of the shell along the axis       | m
        transverseLength   | largest extent normal to the axis (along
                             either of two orthogonal directions)      | m
    \endtable

    (Mills et al. 2004 measure axialLength, D_A, and transverseLength, D_T.)

Usage
    \verbatim
    load
    {
        type            poles;      // or stretch
        force           1e-11;      // [N] on each end
        axis            (0 0 1);
        contactFraction 0.002;      // optional
    }
    \endverbatim

    \table
        Property        | Description                          | Required | Default
        type            | poles or stretch                     | yes |
        force           | F [N] on each end, (0, 1]            | yes |
        axis            | the load axis (non-zero)             | no  | model's
        contactFraction | fraction of the vertices per end, (0, 0.5] | no | model's
    \endtable

SourceFiles
    twoPatchLoad.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidLoadsTwoPatchLoad_H
#define spheroidLoadsTwoPatchLoad_H

#include "spheroidLoad.H"
#include "vector.H"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidLoads
{

/*---------------------------------------------------------------------------*\
                        Class twoPatchLoad Declaration
\*---------------------------------------------------------------------------*/

class twoPatchLoad
:
    public spheroidLoad
{
protected:

    // Protected Data

        //- Force on each end [N]
        const scalar force_;

        //- Unit load axis
        const vector axis_;

        //- Fraction of the vertices per end; < 0: a single vertex
        const scalar contactFraction_;

        //- Force on each end, model units
        scalar forceModel_;

        //- Vertices at the +axis end and at the -axis end
        std::vector<int> plus_, minus_;


    // Protected Member Functions

        //- Centroid of the vertices ids of x
        static dpd::Vec3 patchCentroid
        (
            const dpd::Points& x,
            const std::vector<int>& ids
        );

        //- The axis as a dpd::Vec3
        dpd::Vec3 axis() const
        {
            return dpd::Vec3(axis_.x(), axis_.y(), axis_.z());
        }


public:

    // Constructors

        //- Construct from the load dictionary and the model's defaults
        twoPatchLoad
        (
            const dictionary& dict,
            const vector& defaultAxis,
            const scalar defaultFraction
        );


    //- Destructor
    virtual ~twoPatchLoad() = default;


    // Member Functions

        //- Choose the two patches on the reference shell
        virtual void setUp
        (
            const dpd::Points& referenceShell,
            const dpd::UnitScaling& units
        );

        //- poleDistance, axialLength, transverseLength
        virtual wordList observableNames() const;

        //- m, m, m
        virtual wordList observableUnits() const;

        //- Their values [m]
        virtual scalarList observables
        (
            const dpd::Points& xShell,
            const dpd::UnitScaling& units
        ) const;

        //- Force, axis and patch size, for the log
        string loadSummary() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace spheroidLoads
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
