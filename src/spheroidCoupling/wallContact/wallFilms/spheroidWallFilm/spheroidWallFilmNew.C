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

#include "spheroidWallFilm.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::spheroidWallFilm> Foam::spheroidWallFilm::New
(
    const dictionary& dict,
    const spheroidWallFilmContext& ctx
)
{
    const word modelType
    (
        dict.getOrDefault<word>("actsOn", "fluid", keyType::LITERAL)
    );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "actsOn",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    autoPtr<spheroidWallFilm> film(cstrIter()(dict, ctx));

    Info<< "Wall lubrication: on the " << modelType
        << ", mu = " << film->viscosity_
        << " Pa s, minGap " << film->minGap_
        << " m, wall cell distances " << ctx.minCellDistance << " to "
        << ctx.maxCellDistance << " m";
    film->writeInfo(Info);
    Info<< ", the film where d < ";
    if (film->maxGap_ > 0)
    {
        Info<< "maxGap " << film->maxGap_ << " m";
    }
    else
    {
        Info<< "d_P";
    }
    Info<< nl;

    return film;
}


// ************************************************************************* //
