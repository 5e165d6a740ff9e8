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

#include "spheroidCluster.H"
#include "mathematicalConstants.H"
#include "DynamicList.H"
#include "vectorField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

Foam::List<Foam::vector> Foam::spheroidCluster::centres
(
    const label n,
    const scalar d,
    const scalar gap,
    const vector& c
)
{
    // Directions of a Fibonacci lattice on the unit sphere
    const label nDir = 200;
    List<vector> dir(nDir);
    const scalar golden = constant::mathematical::pi*(3 - std::sqrt(5.0));
    forAll(dir, k)
    {
        const scalar z = 1 - (2*k + 1)/scalar(nDir);
        const scalar r = std::sqrt(max(scalar(0), 1 - z*z));
        dir[k] = vector(r*std::cos(golden*k), r*std::sin(golden*k), z);
    }

    const scalar spacing = d + gap;
    DynamicList<vector> x(n);
    x.append(Zero);
    while (x.size() < n)
    {
        vector centroid = Zero;
        for (const vector& xi : x)
        {
            centroid += xi/scalar(x.size());
        }
        scalar best = GREAT;
        vector pick = Zero;
        for (const vector& xi : x)
        {
            for (const vector& e : dir)
            {
                const vector y = xi + spacing*e;
                bool free = true;
                for (const vector& xj : x)
                {
                    free = free && mag(y - xj) >= spacing*(1 - 1e-9);
                }
                const scalar dist = mag(y - centroid);
                if (free && dist < best - 1e-12*spacing)
                {
                    best = dist;
                    pick = y;
                }
            }
        }
        x.append(pick);
    }
    const vector shift = c - sum(x)/scalar(n);
    List<vector> out(x);
    for (vector& y : out)
    {
        y += shift;
    }
    return out;
}


// ************************************************************************* //
