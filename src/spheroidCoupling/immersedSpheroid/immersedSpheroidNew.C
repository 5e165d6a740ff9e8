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

#include "immersedSpheroid.H"
#include "IOdictionary.H"

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

void Foam::immersedSpheroid::checkStartTime(const Time& runTime)
{
    const fileName file
    (
        runTime.globalPath()/runTime.constant()/"spheroidProperties"
    );
    if (isFile(file) || isFile(file + ".gz"))
    {
        spheroidState::continues(runTime, {"coupling"});
    }
}


Foam::autoPtr<Foam::immersedSpheroid> Foam::immersedSpheroid::New
(
    Time& runTime,
    const fvMesh& mesh
)
{
    if (!found(runTime))
    {
        return nullptr;
    }
    return autoPtr<immersedSpheroid>(new immersedSpheroid(runTime, mesh));
}


bool Foam::immersedSpheroid::found(const Time& runTime)
{
    // (the case's constant/, also for processor directories)
    IOobject io
    (
        "spheroidProperties", runTime.constant(), runTime,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        // A file that exists but is not a dictionary is a mistake, not a
        // case without a spheroid (the undecomposed case's, in parallel)
        const fileName file
        (
            runTime.globalPath()/runTime.constant()/"spheroidProperties"
        );
        if (isFile(file) || isFile(file + ".gz"))
        {
            FatalErrorInFunction
                << "Cannot read " << file << " as an OpenFOAM dictionary:"
                << " expected a FoamFile header with class dictionary and"
                << " object spheroidProperties, then the entries. Fix the file"
                << " (foamDictionary " << file << " shows the problem), or"
                << " remove it to run the flow without a spheroid"
                << exit(FatalError);
        }
        Info<< "No constant/spheroidProperties: no spheroid" << nl << endl;
        return false;
    }
    return true;
}


// ************************************************************************* //
