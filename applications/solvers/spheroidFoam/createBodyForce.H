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

// The kinematic body force fB [m/s2] of the momentum equation: a uniform
// part from constant/bodyForceProperties (optional file) plus, later, the
// forces the immersed spheroid spreads onto the mesh.

IOdictionary bodyForceProperties
(
    IOobject
    (
        "bodyForceProperties",
        runTime.constant(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    )
);

// Entries this file may hold: anything else is a typo, and a silently
// ignored typo in a forcing term is a wrong result.
Foam::spheroidFoam::checkEntries(bodyForceProperties, {"uniform"});

const dimensionedVector uniformBodyForce
(
    "uniform",
    dimAcceleration,
    bodyForceProperties.lookupOrDefault<vector>("uniform", Zero)
);
Info<< "Uniform body force " << uniformBodyForce.value() << " [m/s2]" << nl
    << endl;

volVectorField fB
(
    IOobject
    (
        "fB",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    mesh,
    uniformBodyForce
);

// How fB enters the pressure-velocity coupling: system/fvSolution, PIMPLE
// entry `bodyForce` (default cellSource)
//   cellSource  a source of UEqn (pimpleFoam + fvOptions' way)
//   faceFlux    a face flux beside the pressure's, reconstructed to the cells
//               (buoyantPimpleFoam's force-balanced form): a spread membrane
//               force that a pressure jump balances leaves no spurious
//               velocity through the membrane (the two forms compared:
//               tutorials/capsuleShear/README.md). The cell values come
//               from reconstructFaceFlux.H (not fvc::reconstruct).
enum class bodyForceForm { cellSource, faceFlux };
const Enum<bodyForceForm> bodyForceFormNames
({
    {bodyForceForm::cellSource, "cellSource"},
    {bodyForceForm::faceFlux, "faceFlux"}
});
const bodyForceForm bodyForceMode
(
    Foam::spheroidFoam::getEnum
    (
        pimple.dict(), "bodyForce", bodyForceFormNames,
        bodyForceForm::cellSource,
        "cellSource: a source of UEqn (default), faceFlux: a face flux"
        " beside the pressure's"
    )
);
const bool bodyForceFaceFlux(bodyForceMode == bodyForceForm::faceFlux);
Info<< "Body force fB as a " << bodyForceFormNames[bodyForceMode] << nl
    << endl;
