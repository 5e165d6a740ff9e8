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
    Foam::spheroidLoads::tether

Description
    Holds the spheroid's centroid at a point with a stiff linear spring:
    a captive (held) particle, whose drag in a flow is the tether force at
    steady state.

    With c the centroid of the shell (mean of its N vertices), x0 the
    anchor and k the stiffness, the tether force

    \f[
        \vec{F}_t = -k \, (\vec{c} - \vec{x}_0)
    \f]

    is distributed equally over the shell vertices,
    \f$ \vec{f}_i = \vec{F}_t / N \f$: a uniform force field, so it has no
    torque about the centroid and does not deform the shell (it acts only
    on the rigid-body translation). Core particles, if any, are carried by
    the shell through the core-membrane penalty. Energy
    \f$ U = \tfrac{1}{2} k |\vec{c} - \vec{x}_0|^2 \f$ (prefactor 1/2).

    At steady state in a flow, the hydrodynamic force on the spheroid is
    \f$ \vec{F}_{drag} = -\vec{F}_t = k (\vec{c} - \vec{x}_0) \f$: the
    columns tetherForceX/Y/Z of spheroid.dat give F_t (SI), the force ON
    the spheroid by the tether; the drag is its negative.

    Choice of k: the offset |c - x0| = |F_drag|/k should be small against
    the mesh and the capsule (e.g. 1e-3 of the radius), while the rigid-body
    oscillation of the tethered shell, of angular frequency
    \f$ \omega = \sqrt{k/M} \f$ (M = N m, m the particle mass in SI),
    must be resolved by the DPD time step, \f$ \omega \Delta t \ll 1 \f$
    (the stable step of the membrane does not include the tether: this
    load cannot see the mass and step, so it is the user's check; the
    description line prints k). Without a fluid (dpdSpheroidFoam, no
    core) nothing damps the oscillation: a displaced shell oscillates
    about x0 with the period \f$ 2 \pi \sqrt{M/k} \f$ and a constant
    amplitude (tests/cases/capsuleTether.sh checks both).

Usage
    \verbatim
    load
    {
        type        tether;
        stiffness   1e-3;           // [N/m]
        position    (0 0 0);        // [m] optional
    }
    \endverbatim

    \table
        Property  | Description                         | Required | Default
        type      | tether                              | yes |
        stiffness | k [N/m], (0, 1e3]                   | yes |
        position  | anchor x0 [m]                       | no  | the reference shell's centroid
    \endtable

    Observables (columns of spheroid.dat):
    \table
        Column          | Meaning                                   | Unit
        tetherForceX    | F_t, x component (force on the spheroid)  | N
        tetherForceY    | F_t, y component                          | N
        tetherForceZ    | F_t, z component                          | N
        tetherOffset    | distance |c - x0|                         | m
    \endtable

SourceFiles
    tether.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidLoadsTether_H
#define spheroidLoadsTether_H

#include "spheroidLoad.H"
#include "vector.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidLoads
{

/*---------------------------------------------------------------------------*\
                           Class tether Declaration
\*---------------------------------------------------------------------------*/

class tether
:
    public spheroidLoad
{
    // Private Data

        //- Stiffness k [N/m]
        const scalar stiffness_;

        //- An anchor was given (position); otherwise the reference centroid
        const bool hasPosition_;

        //- Anchor x0 [m] (the given one, or the reference centroid after
        //  setUp)
        vector position_;

        //- Stiffness, model units
        scalar stiffnessModel_;

        //- Anchor, model units
        dpd::Vec3 positionModel_;


    // Private Member Functions

        //- Centroid of the first nShell columns of x
        static dpd::Vec3 centroid(const dpd::Points& x, const label nShell);

        //- Check the entries of dict (FatalIOError on unknown ones), then
        //  read the stiffness
        static scalar readStiffness(const dictionary& dict);


public:

    //- Runtime type information
    TypeName("tether");


    // Constructors

        //- Construct from the load dictionary
        explicit tether(const dictionary& dict);


    //- Destructor
    virtual ~tether() = default;


    // Member Functions

        //- Convert k and x0 to model units (x0: the reference centroid if
        //  no position was given)
        virtual void setUp
        (
            const dpd::Points& referenceShell,
            const dpd::UnitScaling& units
        );

        //- Add F_t/N to each shell vertex
        virtual void addForce
        (
            const dpd::Points& x,
            const label nShell,
            dpd::Points& f
        );

        //- One line for the log
        virtual string description() const;

        //- tetherForceX, tetherForceY, tetherForceZ, tetherOffset
        virtual wordList observableNames() const;

        //- N, N, N, m
        virtual wordList observableUnits() const;

        //- Their values (SI)
        virtual scalarList observables
        (
            const dpd::Points& xShell,
            const dpd::UnitScaling& units
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace spheroidLoads
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
