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

#ifndef reconstructFaceFlux_H
#define reconstructFaceFlux_H

#include "fvc.H"
#include "volFields.H"
#include "surfaceFields.H"

// fvc::reconstruct of a face flux with each cell's tensor inverted alone,
//
//     U_c = [sum_f Sf Sf/|Sf|]^-1 . sum_f (Sf/|Sf|) phi_f
//
// for the face-flux body force of spheroidFoam (bodyForce faceFlux). Why
// not fvc::reconstruct: on the O-grid tube of tutorials/capsuleDrag, v1912's
// field inversion returned a velocity orders of magnitude too large in a
// well-conditioned cell and the run diverged in its first step (v1912's
// inv(tensorField) judges a mesh 2-D from its first cell's tensor); the
// investigation is in tutorials/capsuleDrag/doc/notes.md. 2-D meshes keep
// fvc::reconstruct (their tensor is singular by construction). Header only
// (finiteVolume).

inline Foam::tmp<Foam::volVectorField> reconstructFaceFlux
(
    const Foam::surfaceScalarField& ssf
)
{
    using namespace Foam;

    const fvMesh& mesh = ssf.mesh();
    if (mesh.nSolutionD() < 3)
    {
        return fvc::reconstruct(ssf);
    }

    symmTensorField T(mesh.nCells(), Zero);
    vectorField b(mesh.nCells(), Zero);

    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& Sf = mesh.Sf();
    const scalarField& magSf = mesh.magSf();
    forAll(own, facei)
    {
        const symmTensor t(sqr(Sf[facei])/magSf[facei]);
        const vector v(Sf[facei]/magSf[facei]*ssf[facei]);
        T[own[facei]] += t;
        T[nei[facei]] += t;
        b[own[facei]] += v;
        b[nei[facei]] += v;
    }
    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& p = mesh.boundary()[patchi];
        const labelUList& faceCells = p.faceCells();
        const vectorField& pSf = p.Sf();
        const scalarField& pMagSf = p.magSf();
        const fvsPatchScalarField& pssf = ssf.boundaryField()[patchi];
        forAll(faceCells, i)
        {
            T[faceCells[i]] += sqr(pSf[i])/pMagSf[i];
            b[faceCells[i]] += pSf[i]/pMagSf[i]*pssf[i];
        }
    }

    tmp<volVectorField> tU
    (
        new volVectorField
        (
            IOobject
            (
                "reconstruct(" + ssf.name() + ')',
                mesh.time().timeName(),
                mesh
            ),
            mesh,
            dimensioned<vector>(ssf.dimensions()/dimArea, Zero),
            extrapolatedCalculatedFvPatchField<vector>::typeName
        )
    );
    vectorField& U = tU.ref().primitiveFieldRef();
    forAll(U, celli)
    {
        U[celli] = inv(T[celli]) & b[celli];
    }
    tU.ref().correctBoundaryConditions();

    return tU;
}

#endif
