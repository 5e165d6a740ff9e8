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
    Foam::spheroidCouplings::frictional

Description
    Frictional (Ahlrichs & Dunweg 1999) coupling of the shell vertices to
    the fluid: on shell vertex i at X_i with velocity v_i

    \f[
        F_i = -\zeta \left(v_i - u(X_i)\right)
              + \sqrt{\frac{2 \zeta k_B T}{\Delta t}}\, \xi_i
    \f]

    (\f$ \xi_i \f$ standard normal per component and DPD step, counter-based
    from seed, step and vertex: the same on every processor and on a
    restart), and -F_i is spread to the fluid, so that the pair conserves
    momentum; the noise makes the drag satisfy the fluctuation-dissipation
    theorem at the spheroid's temperature T. Core particles are not coupled
    (they interact with the shell only).

    Stability, checked at start-up: on the particle side the relaxation
    time m/zeta >= 2 dt_dpd (a FatalIOError below); on the fluid side, with
    u held over the step, zeta/K_f < 1 (a Warning above; K_f from
    immersedFluidResponse::stiffness). Default zeta = min(m/(10 dt_dpd),
    0.5 M_f/deltaT), saved in the state. The membrane lets the fluid
    through at F/(N zeta). implicitFluidDrag true gives the fluid the drag
    at u^{n+1}, as the cell term beta (U^{n+1} - U^n) with beta = sum_i
    zeta delta_h(x - X_i)/rho (a Brinkman-type penalisation, Angot, Bruneau
    & Fabrie 1999, on the membrane's band): no fluid-side limit, but
    momentum is then exchanged exactly only in a steady flow (an added
    inertia N zeta deltaT, first order in deltaT). The reasoning and the
    measured limits: doc/notes.md, "The frictional coupling".

    Reference:
    \verbatim
        Ahlrichs, P., Dunweg, B. (1999). Simulation of a single polymer
        chain in solution by combining lattice Boltzmann and molecular
        dynamics. J. Chem. Phys. 111, 8225-8239.
    \endverbatim

Usage
    \verbatim
    coupling
    {
        type            frictional;
        relaxationTime  1e-3;       // or zeta [kg/s]; default: see above
        thermalNoise    true;
        implicitFluidDrag false;
    }
    \endverbatim
    \table
        Property       | Description                          | Required | Default
        type           | frictional                           | no  | frictional
        zeta           | drag coefficient per vertex [kg/s]   | no  | see above
        relaxationTime | m/zeta [s] (instead of zeta)         | no  | see above
        thermalNoise   | add the FDT noise                    | no  | true
        implicitFluidDrag | the fluid's drag at u^{n+1} (below) | no | false
        nSubSteps      | (read by immersedSpheroid)           | no  | auto
    \endtable

SourceFiles
    frictional.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidCouplings_frictional_H
#define spheroidCouplings_frictional_H

#include "spheroidCoupling.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidCouplings
{

/*---------------------------------------------------------------------------*\
                         Class frictional Declaration
\*---------------------------------------------------------------------------*/

class frictional
:
    public spheroidCoupling
{
    // Private Data

        //- Units
        const dpd::UnitScaling units_;

        //- DPD time step [model]
        const scalar dt_;

        //- kBT [model]
        const scalar kBT_;

        //- Seed of the noise
        const std::uint64_t seed_;

        //- Drag coefficient [model]
        scalar zeta_;

        //- Noise amplitude sqrt(2 zeta kBT/dt) [model]; 0 without noise
        scalar sigma_;

        //- Add the noise
        bool noise_;

        //- zeta was given (zeta or relaxationTime), not the default
        bool given_;

        //- The fluid takes the drag at u^{n+1} (implicitFluidDrag)
        bool implicit_;


public:

    //- Runtime type information
    TypeName("frictional");


    // Constructors

        frictional
        (
            const dictionary& dict,
            const spheroidCouplingContext& ctx
        );


    //- Destructor
    virtual ~frictional() = default;


    // Member Functions

        virtual string description() const;

        virtual void force
        (
            const dpd::Points& x,
            const dpd::Points& v,
            const std::uint64_t step,
            const dpd::Points& u,
            dpd::Points& f,
            dpd::Points& Fc
        ) const;

        virtual scalar implicitFluidDrag() const;

        virtual void writeState(dictionary& state) const;

        virtual void readState(const dictionary& state);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace spheroidCouplings
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
