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

Function
    Foam::spheroidCluster::centres

Description
    The cells' centres of a \c cluster in the list \c bodies: n spheres of
    diameter d packed about a centre, each new one touching (centre
    distance d + gap) one already placed, at the free position nearest the
    cluster's centroid so far (candidates: 200 directions of a Fibonacci
    lattice about each placed cell). Deterministic; the result is shifted
    so that the centroid of the centres is the given centre. A compact
    packing (a dimer, a triangle, a tetrahedron, ...), in the spirit of the
    circulating tumour-cell clusters of Au et al. 2016 (PNAS 113:4947).

SourceFiles
    spheroidCluster.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidCluster_H
#define spheroidCluster_H

#include "vectorList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidCluster
{

//- n centres of spheres of diameter d, neighbours d + gap apart, about c
List<vector> centres
(
    const label n,
    const scalar d,
    const scalar gap,
    const vector& c
);

} // End namespace spheroidCluster
} // End namespace Foam

#endif

// ************************************************************************* //
