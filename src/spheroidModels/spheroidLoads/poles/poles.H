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
    Foam::spheroidLoads::poles

Description
    Two opposite point-like loads pushing the two ends of an axis towards
    each other: the indentation test of a thin spherical shell, whose
    linear response is Reissner's (1946)

    \f[
        F = \frac{8 \sqrt{k_c Y}}{R} \, \delta
    \f]

    (delta: indentation of each pole, R: radius, kc: bending rigidity, Y:
    2-D Young modulus), valid for a thin shell (Foppl-von Karman number
    Y R^2/kc >> 1) and delta below the effective thickness
    h = sqrt(12 (1 - nu^2) kc/Y).

    The patches are chosen once, on the reference shell (twoPatchLoad;
    default: the single vertex at each end). The force on each acts along
    the line joining the two patches' centroids:

    \f[
        \vec{f}_i = -\frac{F}{n_+} \vec{e}, \; i \in P_+ \qquad
        \vec{f}_j = +\frac{F}{n_-} \vec{e}, \; j \in P_- \qquad
        \vec{e} = \frac{\vec{c}_+ - \vec{c}_-}{|\vec{c}_+ - \vec{c}_-|}
    \f]

    so it has neither net force nor torque. Why not a fixed direction: two
    opposite pushes on material points along a fixed axis form a couple as
    soon as the points leave the axis, and nothing resists the rotation
    that the couple drives (the membrane viscosity does not damp a rigid
    rotation): the shell turns over (measured on a 100 um shell of 1940
    vertices with kv = 0 at delta = 0.3 h: the indentation ran away after
    ~4 s, 20,000 steps).

Usage
    \verbatim
    load
    {
        type            poles;
        force           1e-11;      // [N] on each pole
        axis            (0 0 1);
    }
    \endverbatim

    \table
        Property        | Description                          | Required | Default
        type            | poles                                | yes |
        force           | F [N] on each pole, (0, 1]           | yes |
        axis            | the load axis (non-zero)             | no  | (0 0 1)
        contactFraction | fraction of the vertices per pole, (0, 0.5] | no | one vertex
    \endtable

SourceFiles
    poles.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidLoadsPoles_H
#define spheroidLoadsPoles_H

#include "twoPatchLoad.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidLoads
{

/*---------------------------------------------------------------------------*\
                            Class poles Declaration
\*---------------------------------------------------------------------------*/

class poles
:
    public twoPatchLoad
{
public:

    //- Runtime type information
    TypeName("poles");


    // Constructors

        //- Construct from the load dictionary
        explicit poles(const dictionary& dict);


    //- Destructor
    virtual ~poles() = default;


    // Member Functions

        //- Add the two central forces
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
