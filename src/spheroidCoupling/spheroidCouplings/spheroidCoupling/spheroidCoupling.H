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
    Foam::spheroidCoupling

Description
    Abstract base of the fluid <-> DPD-shell coupling of spheroidFoam,
    selected at run time by the entry \c type of the sub-dictionary
    \c coupling of constant/spheroidProperties:
    - \c noSlip (default): impermeable, the shell moves with the fluid by a
      Robin-Neumann splitting with no coefficient to set
      (spheroidCouplings::noSlip);
    - \c frictional: Ahlrichs & Dunweg (1999) drag on every shell vertex,
      its reaction spread to the fluid, a porous membrane
      (spheroidCouplings::frictional);
    - \c ibm: classic immersed boundary, the shell vertices advected with
      the fluid and the membrane + core forces on them spread
      (spheroidCouplings::ibm), the stiff limit of \c frictional.

    A coupling works in MODEL units (dpd::UnitScaling) on the shell
    vertices 0 .. Nv-1 of the dpd::SpheroidModel. Per fluid step the owner
    (immersedSpheroid) interpolates the fluid velocity u to the vertices
    once, calls beginStep(), then advances the model n_sub DPD sub-steps
    with u held; in every force evaluation, after all the model's own
    forces, force() adds the coupling force on the vertices to f and
    stores it in Fc. The owner integrates Fc with the velocity-Verlet
    weights (dt/2 (Fc_old + Fc_new) per sub-step), so that the impulse it
    gives the fluid, minus that integral, is exactly what the particles
    received: momentum of fluid + particles is conserved to round-off by
    the coupling (the fluid solver then conserves it to its tolerance).

Usage
    \verbatim
    coupling
    {
        type    noSlip;         // or frictional, ibm
        ...                     // the model's entries
    }
    \endverbatim

SourceFiles
    spheroidCoupling.C
    spheroidCouplingNew.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidCoupling_H
#define spheroidCoupling_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "scalarField.H"

#include "spheroidModel.h"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Struct spheroidCouplingContext Declaration
\*---------------------------------------------------------------------------*/

//- What a coupling model needs to know of its set-up
struct spheroidCouplingContext
{
    //- Model parameters (units, particle mass, kBT, DPD time step)
    const dpd::ModelParameters& params;

    //- Number of shell vertices
    label numShell;

    //- Fluid time step [s]
    scalar deltaT;

    //- Smallest fluid mass a shell vertex drags when all vertices move
    //  together [kg] (rho / interpolate(spread(1)), see immersedSpheroid)
    scalar fluidMass;

    //- Smallest force per unit velocity change of the fluid over one fluid
    //  step when all vertices push together [kg/s]: M_f/deltaT where
    //  inertia dominates, larger where viscosity does (see immersedSpheroid)
    scalar fluidDrag;

    //- Random seed
    std::uint64_t seed;

    //- The velocity-Verlet lambda of the model (0.5: the force evaluation
    //  sees the half-step velocities)
    scalar verletLambda;
};


/*---------------------------------------------------------------------------*\
                      Class spheroidCoupling Declaration
\*---------------------------------------------------------------------------*/

class spheroidCoupling
{
protected:

    // Protected Data

        //- The sub-dictionary coupling
        const dictionary dict_;

        //- Shell vertex mass rho_s A0tot/Nv [model]
        const scalar mass_;

        //- Number of shell vertices
        const label numShell_;


public:

    //- Runtime type information
    TypeName("spheroidCoupling");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            spheroidCoupling,
            dictionary,
            (
                const dictionary& dict,
                const spheroidCouplingContext& ctx
            ),
            (dict, ctx)
        );


    // Constructors

        //- Construct from the coupling dictionary
        spheroidCoupling
        (
            const dictionary& dict,
            const spheroidCouplingContext& ctx
        );

        //- No copy construct
        spheroidCoupling(const spheroidCoupling&) = delete;

        //- No copy assignment
        void operator=(const spheroidCoupling&) = delete;


    // Selectors

        //- Select by the entry type of dict (default noSlip); unknown
        //  names list the valid ones
        static autoPtr<spheroidCoupling> New
        (
            const dictionary& dict,
            const spheroidCouplingContext& ctx
        );


    //- Destructor
    virtual ~spheroidCoupling() = default;


    // Member Functions

        //- One-line description for the log
        virtual string description() const = 0;

        //- Before the sub-steps of a fluid step, with u the fluid velocity
        //  at the shell vertices (model units). May reset the model's
        //  shell velocities and forces; whatever momentum that gives the
        //  particles is ADDED to J (impulse per vertex, model units) and a
        //  changed force of the last evaluation is reflected in FcOld.
        virtual void beginStep
        (
            dpd::SpheroidModel& model,
            const dpd::Points& u,
            dpd::Points& FcOld,
            dpd::Points& J
        )
        {}

        //- After the sub-steps: may add to J (ibm: the shell's momentum
        //  from bounce-back events, which a massless shell passes on)
        virtual void endStep
        (
            const dpd::SpheroidModel& model,
            const dpd::Points& u,
            dpd::Points& J
        )
        {}

        //- Does the coupling need the fluid's response at the vertices
        //  each step (setFluidResponse)?
        virtual bool usesFluidResponse() const
        {
            return false;
        }

        //- Before beginStep: at each vertex the fluid-side stiffness K_i
        //  [kg/s] and the fluid mass dragged M_i [kg]
        //  (immersedFluidResponse::vertexResponse)
        virtual void setFluidResponse
        (
            const scalarField& K,
            const scalarField& M
        )
        {}

        //- Do the shell vertices carry momentum (their DPD mass)? False
        //  for massless markers (ibm): the particles' momentum is then
        //  that of the core
        virtual bool massiveShell() const
        {
            return true;
        }

        //- In a force evaluation at DPD step `step`, after all the model's
        //  other forces: add the coupling force on the shell vertices to
        //  f and set Fc (3 x Nv) to it
        virtual void force
        (
            const dpd::Points& x,
            const dpd::Points& v,
            const std::uint64_t step,
            const dpd::Points& u,
            dpd::Points& f,
            dpd::Points& Fc
        ) const = 0;

        //- The part of the drag per vertex [kg/s] that the FLUID takes
        //  implicitly, at u^{n+1} (immersedSpheroid::dragCoefficient);
        //  0: all of the coupling force is explicit (the default)
        virtual scalar implicitFluidDrag() const
        {
            return 0;
        }

        //- Entries to save for an exact restart
        virtual void writeState(dictionary& state) const
        {}

        //- Restore from a saved state
        virtual void readState(const dictionary& state)
        {}
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
