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
    Foam::spheroidInteriorIndicator

Description
    Indicator of a closed shell's interior on the cells of a mesh: 1 inside,
    0 outside, a smoothed Heaviside of half width w across the membrane,
        I = (1 - r - sin(pi r)/pi)/2,  r = s/w,
    s = n_j.(x - X_j) the signed distance of the cell centre x from the
    nearest vertex X_j (n_j its area-weighted outward normal). Only the
    cells in the shell's bounding box, inflated by w, are visited.

SourceFiles
    spheroidInteriorIndicator.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidInteriorIndicator_H
#define spheroidInteriorIndicator_H

#include "volFields.H"
#include "types.h"

#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Set I from the shell vertices X [m], its triangles and the half width
//  w [m] of the transition
void spheroidInteriorIndicator
(
    const pointField& X,
    const std::vector<dpd::Triangle>& triangles,
    const scalar w,
    volScalarField& I
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
