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

#include "spheroidInteriorIndicator.H"
#include "boundBox.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::spheroidInteriorIndicator
(
    const pointField& X,
    const std::vector<dpd::Triangle>& triangles,
    const scalar w,
    volScalarField& I
)
{
    vectorField n(X.size(), Zero);
    for (const auto& t : triangles)
    {
        const vector a = X[t[1]] - X[t[0]], b = X[t[2]] - X[t[0]];
        const vector an = 0.5*(a ^ b);
        n[t[0]] += an;
        n[t[1]] += an;
        n[t[2]] += an;
    }
    n /= mag(n) + VSMALL;

    boundBox bb(X, false);
    bb.inflate(0);
    bb.min() -= vector::one*w;
    bb.max() += vector::one*w;

    scalarField& If = I.primitiveFieldRef();
    If = 0;
    const vectorField& C = I.mesh().C();
    forAll(C, celli)
    {
        const point& x = C[celli];
        if (!bb.contains(x))
        {
            continue;
        }
        label j = 0;
        scalar best = GREAT;
        forAll(X, k)
        {
            const scalar d2 = magSqr(x - X[k]);
            if (d2 < best)
            {
                best = d2;
                j = k;
            }
        }
        const scalar s = (n[j] & (x - X[j]));
        if (s <= -w)
        {
            If[celli] = 1;
        }
        else if (s < w)
        {
            const scalar r = s/w;
            If[celli] =
                0.5
               *(
                    1 - r
                  - std::sin(constant::mathematical::pi*r)
                   /constant::mathematical::pi
                );
        }
    }
    I.correctBoundaryConditions();
}


// ************************************************************************* //
