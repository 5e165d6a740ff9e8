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

\*---------------------------------------------------------------------------*/

#include "immersedFluidResponse.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::tmp<Foam::scalarField>
Foam::immersedFluidResponse::inverseMomentumDiagonal
(
    const fvMesh& mesh,
    const scalar nu,
    const scalar deltaT
)
{
    // a_c, the diagonal of the momentum matrix per unit volume,
    //     a_c = 1/deltaT + nu sum_f |S_f| delta_f / V_c
    // (Euler, the orthogonal part of the Laplacian): 1/deltaT alone when
    // inertia dominates, nu/h^2 in Stokes flow, where the viscous term
    // holds the velocity far more firmly. Internal and coupled faces only,
    // so that every decomposition gives the same value (walls would only
    // raise a_c: the bound stays on the safe side).
    scalarField a(mesh.nCells(), 1/deltaT);
    if (nu > 0)
    {
        const surfaceScalarField& dc = mesh.deltaCoeffs();
        const surfaceScalarField& magSf = mesh.magSf();
        const scalarField& V = mesh.V();
        const labelUList& own = mesh.owner();
        const labelUList& nei = mesh.neighbour();
        forAll(nei, facei)
        {
            const scalar c = nu*magSf[facei]*dc[facei];
            a[own[facei]] += c/V[own[facei]];
            a[nei[facei]] += c/V[nei[facei]];
        }
        forAll(mesh.boundary(), patchi)
        {
            const fvPatch& pp = mesh.boundary()[patchi];
            if (!pp.coupled())
            {
                continue;
            }
            const scalarField& pdc = dc.boundaryField()[patchi];
            const scalarField& pSf = magSf.boundaryField()[patchi];
            const labelUList& fc = pp.faceCells();
            forAll(fc, i)
            {
                a[fc[i]] += nu*pSf[i]*pdc[i]/V[fc[i]];
            }
        }
    }
    return tmp<scalarField>(new scalarField(1/a));
}


void Foam::immersedFluidResponse::collectiveResponse
(
    const label nv,
    const scalarField& perCell,
    scalarField& b1,
    scalarField& b
) const
{
    // b_i = sum_c w_ic r_c W_c, W = spread(1) = sum_j w_jc/V_c: at vertex
    // i, the response when every vertex pushes with a unit force and cell c
    // answers a force density with r_c; b1 the same with r_c = 1
    scalarField W(mesh_.nCells(), Zero);
    stencil_.spread(scalarField(nv, 1.0), W);
    stencil_.interpolate(W, b1);
    W *= perCell;
    stencil_.interpolate(W, b);
    b1 = max(b1, VSMALL);
    b = max(b, VSMALL);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedFluidResponse::immersedFluidResponse
(
    const fvMesh& mesh,
    const immersedBoundaryStencil& stencil,
    const scalar rho,
    const scalar nu,
    const scalar deltaT
)
:
    mesh_(mesh),
    stencil_(stencil),
    rho_(rho),
    invA_(inverseMomentumDiagonal(mesh, nu, deltaT))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::immersedFluidResponse::fluidMass(const label nv) const
{
    // rho over the response with r_c = 1 [1/m^3]: the inverse of the
    // velocity change per unit impulse when all vertices push together
    scalarField b1, b;
    collectiveResponse(nv, invA_, b1, b);
    return rho_/gMax(b1);
}


void Foam::immersedFluidResponse::vertexResponse
(
    const label nv,
    scalarField& K,
    scalarField& M
) const
{
    // As fluidMass, per vertex, and per unit force over one fluid step: a
    // force density f changes the cell velocity by f/(rho a_c) in a step
    collectiveResponse(nv, invA_, M, K);
    M = rho_/M;
    K = rho_/K;
}


Foam::scalar Foam::immersedFluidResponse::stiffness(const label nv) const
{
    scalarField K, M;
    vertexResponse(nv, K, M);
    return gMin(K);
}


// ************************************************************************* //
