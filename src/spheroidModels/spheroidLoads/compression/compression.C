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

#include "compression.H"
#include "checkEntries.H"
#include "spheroidEntryChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace spheroidLoads
{
    defineTypeNameAndDebug(compression, 0);
    addToRunTimeSelectionTable(spheroidLoad, compression, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidLoads::compression::compression(const dictionary& dict)
:
    spheroidLoad(dict),
    force_(spheroidFoam::getInRange(dict, "force", 0, 1, true, false, "N")),
    contactFraction_
    (
        spheroidFoam::getInRangeOrDefault
        (
            dict, "contactFraction", 0.05, 0, 0.125, true, false, ""
        )
    ),
    load_()
{
    spheroidFoam::checkEntries(dict, {"type", "force", "contactFraction"});
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::spheroidLoads::compression::setUp
(
    const dpd::Points& referenceShell,
    const dpd::UnitScaling& units
)
{
    try
    {
        load_ = dpd::compressionLoad
        (
            referenceShell, units.forceToModel(force_), contactFraction_
        );
    }
    catch (const dpd::InputError& err)
    {
        spheroidFoam::coreInputError(dict_, err, "Cannot set up the load");
    }
}


void Foam::spheroidLoads::compression::addForce
(
    const dpd::Points& x,
    const label nShell,
    dpd::Points& f
)
{
    load_.apply(x, nShell, f);
}


Foam::string Foam::spheroidLoads::compression::description() const
{
    OStringStream os;
    os  << "compression: " << force_ << " N on each of +X, -X, +Y, -Y, "
        << "contactFraction " << contactFraction_ << " (following patches)";
    return os.str();
}


// ************************************************************************* //
