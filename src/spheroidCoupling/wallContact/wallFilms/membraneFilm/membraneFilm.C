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

#include "membraneFilm.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidWallFilms
{
    defineTypeNameAndDebug(membraneFilm, 0);
    addToRunTimeSelectionTable(spheroidWallFilm, membraneFilm, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidWallFilms::membraneFilm::membraneFilm
(
    const dictionary& dict,
    const spheroidWallFilmContext& ctx
)
:
    spheroidWallFilm
    (
        dict, ctx, {"actsOn", "minGap", "maxGap", "thermalNoise"}
    ),
    noise_(dict.getOrDefault<bool>("thermalNoise", true, keyType::LITERAL)),
    relaxationSteps_(0)
{
    const dpd::ModelParameters& params = ctx.params;
    lubrication_.kBT = noise_ ? params.kBT : 0;

    // The explicit friction's stability bound, as the coupling's: m/gamma
    // of the largest vertex area (1.5 x the mean: the shell stretches) at
    // minGap at least 2 DPD steps
    const scalar aMax = 1.5*params.areaTotal/max(params.numVertices, 1);
    const scalar tau = params.vertexMass/lubrication_.maxFriction(aMax);
    if (tau < 2*params.timeStep)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'minGap' " << minGap_ << " m in " << dict.name()
            << ": the film friction mu a/minGap gives m/gamma = "
            << units_.timeToSI(tau) << " s, below 2 x the DPD time step "
            << units_.timeToSI(params.timeStep) << " s: the explicit"
            << " friction is unstable. Raise minGap" << exit(FatalIOError);
    }
    relaxationSteps_ = tau/params.timeStep;
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::spheroidWallFilms::membraneFilm::writeInfo(Ostream& os) const
{
    os  << ", thermal noise " << (noise_ ? "on" : "off")
        << ", m/gamma at minGap " << relaxationSteps_ << " DPD steps";
}


// ************************************************************************* //
