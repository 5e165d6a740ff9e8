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

#include "spheroidProperties.H"
#include "spheroidEntryChecks.H"
#include "checkEntries.H"
#include "getEnum.H"
#include "mathematicalConstants.H"

#include "meshCheck.h"
#include "meshIO.h"
#include "sphereMesh.h"

// * * * * * * * * * * * * * * * Local Data  * * * * * * * * * * * * * * * * //

namespace
{

// shape { type }
enum class shapeType { sphere, file };
const Foam::Enum<shapeType> shapeTypeNames
({
    {shapeType::sphere, "sphere"},
    {shapeType::file, "file"}
});

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::spheroidProperties::readShape()
{
    using namespace spheroidFoam;

    const dictionary& d = dict_.subDict("shape");
    const shapeType type =
        getEnum
        (
            d, "type", shapeTypeNames,
            "sphere: a triangulated sphere of numVertices, file: a closed"
            " surface (OFF or STL)"
        );

    // Model length unit, eq. 15 (as dpd::UnitScaling::fromMembrane)
    const scalar lengthUnit = params_.diameter/params_.d0Model;

    if (type == shapeType::sphere)
    {
        checkEntries(d, {"type", "numVertices"});
        params_.numVertices = d.get<label>("numVertices", keyType::LITERAL);
        // The smallest shell is the icosahedron; above maxNumVertices the
        // mesh generation alone takes minutes and the run memory in GB
        const label maxNumVertices = 100000;
        if (params_.numVertices < 12 || params_.numVertices > maxNumVertices)
        {
            FatalIOErrorInFunction(d)
                << "Entry 'numVertices' = " << params_.numVertices
                << " in dictionary " << d.name() << ": expected an integer"
                << " in [12, " << maxNumVertices << "] (12: the icosahedron;"
                << " the paper's shell has 1940)"
                << exit(FatalIOError);
        }
        try
        {
            // Diameter D0^M in model units, centred at the origin
            shell_ = dpd::makeSphere(params_.numVertices, 0.5*params_.d0Model);
        }
        catch (const dpd::InputError& err)
        {
            coreInputError(d, err, "Cannot build the sphere mesh");
        }
    }
    else
    {
        checkEntries(d, {"type", "file", "scale"});
        fileName file = d.get<fileName>("file", keyType::LITERAL);
        file.expand();
        if (!file.isAbsolute())
        {
            file = runTime_.path()/file;
        }
        const scalar scale = getPositive(d, "scale", "m per file unit");
        try
        {
            shell_ = dpd::readSurface(file);
            shell_.x *= scale/lengthUnit;
            dpd::checkClosedSurface(shell_, file);
        }
        catch (const dpd::InputError& err)
        {
            coreInputError(d, err, "Entry 'file': cannot use the surface");
        }
        // Its size must be the declared one (every length is scaled by
        // diameter/d0Model, eq. 15): a wrong scale or another shape's file
        // would give a model of another size
        const scalar dEqual =
            cbrt(6*dpd::signedVolume(shell_)/constant::mathematical::pi);
        const scalar ratio = dEqual/params_.d0Model;
        if (!(ratio > 1/1.5 && ratio < 1.5))
        {
            FatalIOErrorInFunction(d)
                << "The surface " << file << " (scale " << scale
                << " m per file unit) has the volume of a sphere of diameter "
                << dEqual*lengthUnit << " m, but 'diameter' = "
                << params_.diameter << " m in " << dict_.name() << ":"
                << " expected them within a factor 1.5. Check 'scale' (m per"
                << " file unit: 1e-6 for a file in um) and 'diameter' (the"
                << " diameter of the sphere of the same volume)"
                << exit(FatalIOError);
        }
        params_.numVertices = shell_.numVertices();
    }
}


// ************************************************************************* //
