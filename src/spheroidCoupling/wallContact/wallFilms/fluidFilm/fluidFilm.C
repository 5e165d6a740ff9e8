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

#include "fluidFilm.H"
#include "addToRunTimeSelectionTable.H"
#include "getEnum.H"

// * * * * * * * * * * * * * * * * Local Data  * * * * * * * * * * * * * * * //

namespace
{

// resolvedPart: the wall shear the mesh already has
enum class resolvedShear { assumed, measured };
const Foam::Enum<resolvedShear> resolvedShearNames
({
    {resolvedShear::assumed, "assumed"},
    {resolvedShear::measured, "measured"}
});

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidWallFilms
{
    defineTypeNameAndDebug(fluidFilm, 0);
    addToRunTimeSelectionTable(spheroidWallFilm, fluidFilm, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidWallFilms::fluidFilm::fluidFilm
(
    const dictionary& dict,
    const spheroidWallFilmContext& ctx
)
:
    spheroidWallFilm
    (
        dict, ctx, {"actsOn", "resolvedPart", "minGap", "maxGap"}
    ),
    measured_
    (
        spheroidFoam::getEnum
        (
            dict, "resolvedPart", resolvedShearNames, resolvedShear::assumed,
            "assumed: mu v/d_P, measured: mu u_P/d_P"
        ) == resolvedShear::measured
    )
{}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::spheroidWallFilms::fluidFilm::writeInfo(Ostream& os) const
{
    os  << ", resolved part "
        << resolvedShearNames
           [
               measured_ ? resolvedShear::measured : resolvedShear::assumed
           ];
}


// ************************************************************************* //
