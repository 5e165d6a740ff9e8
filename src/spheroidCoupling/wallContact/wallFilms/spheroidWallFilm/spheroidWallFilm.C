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
#include "spheroidEntryChecks.H"
#include "checkEntries.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(spheroidWallFilm, 0);
    defineRunTimeSelectionTable(spheroidWallFilm, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidWallFilm::spheroidWallFilm
(
    const dictionary& dict,
    const spheroidWallFilmContext& ctx,
    const wordList& entries
)
:
    units_(ctx.params.units),
    viscosity_(ctx.viscosity),
    minGap_(0.1*ctx.range),
    maxGap_(0),
    lubrication_()
{
    using namespace spheroidFoam;
    checkEntries(dict, entries);
    if (viscosity_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Sub-grid lubrication (" << dict.name() << ") needs the"
            << " fluid's viscosity: entry 'nu' [m^2/s] of constant/"
            << "transportProperties, with 'rho' [kg/m^3]"
            << exit(FatalIOError);
    }
    if (dict.found("minGap", keyType::LITERAL))
    {
        minGap_ = getInRange(dict, "minGap", 0, 1e-3, true, false, "m");
    }
    if (dict.found("maxGap", keyType::LITERAL))
    {
        maxGap_ = getInRange(dict, "maxGap", 0, 1e-3, true, false, "m");
        if (maxGap_ <= minGap_)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'maxGap' " << maxGap_ << " m in " << dict.name()
                << ": expected more than minGap " << minGap_ << " m (the"
                << " film lies between them)" << exit(FatalIOError);
        }
    }

    lubrication_.viscosity = units_.viscosityToModel(viscosity_);
    lubrication_.minGap = units_.lengthToModel(minGap_);
    lubrication_.kBT = 0;
    lubrication_.dt = ctx.params.timeStep;
}


// ************************************************************************* //
