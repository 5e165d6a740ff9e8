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
    Foam::immersedFluidResponse

Description
    The fluid's response at the shell vertices of an immersed spheroid,
    when all vertices push together: the fluid mass a vertex drags, M_i,
    and the force per unit velocity change over one fluid step, K_i
    (inertia and viscosity), from the diagonal a_c of the momentum matrix
    per volume and the stencil's spread and interpolation. The couplings
    take their stability bounds from it (spheroidCoupling).

Usage
    \verbatim
    immersedFluidResponse fluid(mesh, stencil, rho, nu, deltaT);
    const scalar Mf = fluid.fluidMass(nv);        // [kg]
    fluid.vertexResponse(nv, K, M);               // [kg/s], [kg]
    \endverbatim

SourceFiles
    immersedFluidResponse.C

\*---------------------------------------------------------------------------*/

#ifndef immersedFluidResponse_H
#define immersedFluidResponse_H

#include "immersedBoundaryStencil.H"
#include "fvMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                    Class immersedFluidResponse Declaration
\*---------------------------------------------------------------------------*/

class immersedFluidResponse
{
    // Private Data

        //- The mesh and the stencil of the shell vertices
        const fvMesh& mesh_;
        const immersedBoundaryStencil& stencil_;

        //- Fluid density [kg/m3]
        const scalar rho_;

        //- 1/a_c per cell [s]
        const scalarField invA_;


    // Private Member Functions

        //- 1/a_c, a_c the momentum matrix's diagonal per volume [s], for
        //  kinematic viscosity nu [m2/s] and fluid step deltaT [s]
        static tmp<scalarField> inverseMomentumDiagonal
        (
            const fvMesh& mesh,
            const scalar nu,
            const scalar deltaT
        );

        //- Response at each of the nv vertices when all push with a unit
        //  force and each cell answers a force density with perCell (b),
        //  or with 1 (b1)
        void collectiveResponse
        (
            const label nv,
            const scalarField& perCell,
            scalarField& b1,
            scalarField& b
        ) const;


public:

    // Constructors

        //- From the mesh, the stencil, rho [kg/m3], the kinematic
        //  viscosity nu [m2/s] (0: inertia alone) and deltaT [s]
        immersedFluidResponse
        (
            const fvMesh& mesh,
            const immersedBoundaryStencil& stencil,
            const scalar rho,
            const scalar nu,
            const scalar deltaT
        );


    // Member Functions

        //- The fluid mass a vertex drags, smallest over the vertices [kg]
        scalar fluidMass(const label nv) const;

        //- At each vertex: K_i [kg/s] and M_i [kg]
        void vertexResponse
        (
            const label nv,
            scalarField& K,
            scalarField& M
        ) const;

        //- The smallest K_i [kg/s]
        scalar stiffness(const label nv) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
