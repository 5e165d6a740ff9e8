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
#include "Enum.H"
#include "suspendFpeTraps.H"

#include "derivedProperties.h"
#include "prestress.h"

#include <limits>

// * * * * * * * * * * * * * * * Local Data  * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

const Enum<dpd::MembraneLaw> membraneLawNames
({
    { dpd::MembraneLaw::WlcPow, "wlcPow" },
    { dpd::MembraneLaw::NeoHookean, "neoHookean" },
    { dpd::MembraneLaw::Skalak, "skalak" },
});

const Enum<dpd::SpringRestLength> restLengthNames
({
    { dpd::SpringRestLength::PerEdge, "perEdge" },
    { dpd::SpringRestLength::Mean, "mean" },
});

const Enum<dpd::AreaReference> areaReferenceNames
({
    { dpd::AreaReference::PerTriangle, "perTriangle" },
    { dpd::AreaReference::Mean, "mean" },
});

const Enum<dpd::SpontaneousAngle> spontaneousAngleNames
({
    { dpd::SpontaneousAngle::Fedosov, "fedosov" },
    { dpd::SpontaneousAngle::ReferenceShape, "referenceShape" },
});

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::spheroidProperties::readPhysical()
{
    using namespace spheroidFoam;
    const dictionary& d = dict_;
    dpd::SpheroidParameters& p = params_;

    // Required, and in a plausible range (eq. 15 scales by them): from a
    // 0.1 um vesicle to a 1 cm tumour; a temperature up to 1e4 K (near 0:
    // athermal benchmarks)
    p.diameter = getInRange(d, "diameter", 1e-7, 1e-2, false, false, "m");
    p.temperature = getInRange(d, "temperature", 0, 1e4, true, false, "K");

    const bool hasMu = d.found("shearModulus", keyType::LITERAL);
    const bool hasY = d.found("youngModulus", keyType::LITERAL);
    if (hasMu == hasY)
    {
        FatalIOErrorInFunction(d)
            << (hasMu ? "Both" : "Neither") << " of the entries 'shearModulus'"
            << " [N/m] and 'youngModulus' [N/m] given in dictionary "
            << d.name() << ": give exactly one of them"
            << exit(FatalIOError);
    }
    // Plausible ranges: wide around cells and capsules (a red cell's shear
    // modulus is of order 1e-5 N/m and its bending rigidity 1e-19 J,
    // elastic capsules reach 0.1 N/m), narrow enough to catch a value in
    // another unit or with a slipped exponent
    p.shearModulus.reset();
    p.youngModulus.reset();
    if (hasMu)
    {
        p.shearModulus = getInRange(d, "shearModulus", 1e-12, 10, false, false, "N/m");
    }
    else
    {
        p.youngModulus = getInRange(d, "youngModulus", 1e-12, 10, false, false, "N/m");
    }

    p.bendingRigidity = getInRange(d, "bendingRigidity", 0, 1e-9, false, false, "J");
    p.ka = getInRange(d, "ka", 0, 1e3, true, false, "N/m");
    p.kd = getInRange(d, "kd", 0, 1e3, true, false, "N/m");
    p.kv = getInRange(d, "kv", 0, 1e12, false, false, "Pa");
    volumeConstraintOff_ = (p.kv == 0);
    p.membraneViscosity =
        getInRange(d, "membraneViscosity", 0, 1e3, true, false, "Pa s");
    p.prestress = getInRangeOrDefault
    (
        d, "prestress", 0, 0, dpd::kMaxPrestress, false, true, ""
    );

    p.x0 = getInRangeOrDefault(d, "x0", 1.0/2.2, 0, 1, true, true, "");
    p.m = getInRangeOrDefault(d, "m", 2.0, 0, 10, true, false, "");
    p.gammaCOverGammaT = getInRangeOrDefault
    (
        d, "gammaCOverGammaT", 1.0/3.0, 1.0/3.0, GREAT, false, false, ""
    );
    p.outerViscosity =
        getInRangeOrDefault(d, "outerViscosity", 1.2e-3, 0, 1e3, false, false, "Pa s");
    p.innerViscosity =
        getInRangeOrDefault(d, "innerViscosity", 6e-3, 0, 1e3, false, false, "Pa s");

    p.d0Model = getPositiveOrDefault(d, "d0Model", 286.07, "model");
    p.youngModel = getPositiveOrDefault(d, "youngModel", 400.0, "model");
    p.membraneViscosityModel =
        getPositiveOrDefault(d, "membraneViscosityModel", 400.0*5.1e-2, "model");
    p.particleMass = getPositiveOrDefault(d, "particleMassModel", 1.0, "model");
    p.shellSurfaceDensity = getPositiveOrDefault
    (
        d, "shellSurfaceDensityModel", dpd::kDefaultShellSurfaceDensity, "model"
    );
    p.timeStepSafety =
        getInRangeOrDefault(d, "timeStepSafety", 0.2, 0, 1, true, false, "");

    // The time step is the controlDict's deltaT (see dpdSpheroid)
    p.timeStep.reset();
}


void Foam::spheroidProperties::readOptions()
{
    using namespace spheroidFoam;
    const dictionary& d = dict_;

    options_.seed = static_cast<std::uint64_t>(getLabelOrDefault(d, "seed", 1, 0));
    options_.law = membraneLawNames.getOrDefault
    (
        "membraneLaw", d, dpd::MembraneLaw::WlcPow
    );
    if (d.found("skalakC", keyType::LITERAL))
    {
        if (options_.law != dpd::MembraneLaw::Skalak)
        {
            FatalIOErrorInFunction(d)
                << "Entry 'skalakC' in dictionary " << d.name()
                << " is only used with membraneLaw skalak (membraneLaw is "
                << membraneLawNames[options_.law] << ')'
                << exit(FatalIOError);
        }
        options_.skalakC = getInRange(d, "skalakC", 0, 1e4, true, false, "");
    }
    options_.restLength = restLengthNames.getOrDefault
    (
        "restLength", d, dpd::SpringRestLength::PerEdge
    );
    options_.areaReference = areaReferenceNames.getOrDefault
    (
        "areaReference", d, dpd::AreaReference::PerTriangle
    );
    options_.spontaneousAngle = spontaneousAngleNames.getOrDefault
    (
        "spontaneousAngle", d, dpd::SpontaneousAngle::Fedosov
    );
    options_.lambda =
        getInRangeOrDefault(d, "verletLambda", 0.5, 0, 1, false, false, "");
}


void Foam::spheroidProperties::readCore()
{
    using namespace spheroidFoam;
    dpd::SpheroidParameters& p = params_;

    const dictionary& d = dict_.subOrEmptyDict("core");
    checkEntries
    (
        d,
        {
            "enabled", "numberDensity", "cutoff", "repulsionModel",
            "gammaModel", "penaltyStrength", "penaltyRange"
        }
    );

    p.hasCore = d.getOrDefault<bool>("enabled", true, keyType::LITERAL);
    p.coreNumberDensity = getPositiveOrDefault
    (
        d, "numberDensity", dpd::kDefaultCoreNumberDensity, "1/m^3"
    );
    p.coreCutoff = getPositiveOrDefault
    (
        d, "cutoff", dpd::kDefaultCoreCutoff, "m"
    );
    p.coreRepulsion =
        getInRangeOrDefault(d, "repulsionModel", 20, 0, GREAT, false, false, "model");
    p.coreGamma =
        getInRangeOrDefault(d, "gammaModel", 20, 0, GREAT, false, false, "model");

    // SI values; converted with the model units in modelParameters()
    penaltyStrengthSI_ = getPositiveOrDefault(d, "penaltyStrength", -1, "N/m");

    // Length unit of eq. 15, as dpd::UnitScaling::fromMembrane builds it
    const scalar lengthUnit = p.diameter/p.d0Model;
    const scalar range = getPositiveOrDefault(d, "penaltyRange", -1, "m");
    options_.penaltyRange = range > 0 ? range/lengthUnit : -1.0;
}


void Foam::spheroidProperties::readOutput()
{
    using namespace spheroidFoam;

    const dictionary& d = dict_.subOrEmptyDict("output");
    checkEntries
    (
        d, {"cameraDirection", "cameraHorizontal", "numPoints", "interval"}
    );

    const vector dir = getDirectionOrDefault(d, "cameraDirection", vector(0, 1, 0));
    const vector hor = getDirectionOrDefault(d, "cameraHorizontal", vector(0, 0, 1));
    try
    {
        camera_ = dpd::Camera::fromDirection
        (
            dpd::Vec3(dir.x(), dir.y(), dir.z()),
            dpd::Vec3(hor.x(), hor.y(), hor.z())
        );
    }
    catch (const dpd::InputError& err)
    {
        coreInputError(d, err, "Entries 'cameraDirection', 'cameraHorizontal'");
    }
    numPoints_ = getLabelOrDefault(d, "numPoints", 10, 3);
    outputInterval_ = getPositiveOrDefault(d, "interval", -1, "s");
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidProperties::spheroidProperties
(
    const Time& runTime,
    const wordList& extraEntries
)
:
    runTime_(runTime),
    body_(),
    dict_
    (
        IOdictionary
        (
            IOobject
            (
                "spheroidProperties",
                runTime.constant(),
                runTime,
                IOobject::MUST_READ,
                IOobject::NO_WRITE,
                false
            )
        )
    ),
    params_(),
    options_(),
    volumeConstraintOff_(false),
    penaltyStrengthSI_(-1),
    camera_(),
    numPoints_(10),
    outputInterval_(-1),
    shell_()
{
    read(extraEntries);
}


Foam::spheroidProperties::spheroidProperties
(
    const Time& runTime,
    const dictionary& dict,
    const word& body,
    const wordList& extraEntries
)
:
    runTime_(runTime),
    body_(body),
    dict_(dict),
    params_(),
    options_(),
    volumeConstraintOff_(false),
    penaltyStrengthSI_(-1),
    camera_(),
    numPoints_(10),
    outputInterval_(-1),
    shell_()
{
    read(extraEntries);
}



void Foam::spheroidProperties::read(const wordList& extraEntries)
{
    wordList allowed
    ({
            "diameter", "temperature", "shearModulus", "youngModulus",
            "bendingRigidity", "ka", "kd", "kv", "membraneViscosity",
            "x0", "m", "gammaCOverGammaT", "outerViscosity",
            "innerViscosity", "d0Model", "youngModel",
            "membraneViscosityModel", "particleMassModel",
            "shellSurfaceDensityModel", "timeStepSafety",
            "seed", "membraneLaw", "skalakC", "restLength", "areaReference",
            "spontaneousAngle", "prestress",
            "verletLambda", "shape", "core", "load", "output"
    });
    allowed.append(extraEntries);
    spheroidFoam::checkEntries(dict_, allowed);

    readPhysical();
    readOptions();
    readCore();
    readOutput();
    readShape();

    // The load is selected by its owner (spheroidLoad::New); it must exist
    if (!dict_.isDict("load"))
    {
        FatalIOErrorInFunction(dict_)
            << "Sub-dictionary 'load' not found in dictionary " << dict_.name()
            << " (e.g. load { type none; })"
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

dpd::ModelParameters Foam::spheroidProperties::modelParameters
(
    const scalar timeStepModel
) const
{
    dpd::SpheroidParameters in = params_;

    // Work-around: dpd::validate() rejects kv = 0 although the volume
    // constraint accepts it (kv = 0: no force, no energy). Derive with the
    // smallest positive kv, then switch the constraint off.
    if (volumeConstraintOff_)
    {
        in.kv = std::numeric_limits<double>::min();
    }

    const dpd::ReferenceShape ref = dpd::referenceShape(shell_);

    // Inputs far out of range overflow in the derivation: inf, which the
    // DPD core reports naming the entries (dpd::InputError), not a trap
    spheroidFoam::suspendFpeTraps noTraps;
    try
    {
        // Units first: the penalty strength is given in SI
        if (penaltyStrengthSI_ > 0)
        {
            const dpd::ModelParameters p0 = dpd::deriveModelParameters(in, ref);
            in.penaltyStrength = p0.units.modulusToModel(penaltyStrengthSI_);
        }
        if (timeStepModel > 0)
        {
            in.timeStep = timeStepModel;
        }

        dpd::ModelParameters p = dpd::deriveModelParameters(in, ref);
        if (volumeConstraintOff_)
        {
            p.kv = 0;
            p.physical.kv = 0;
        }
        return p;
    }
    catch (const dpd::InputError& err)
    {
        spheroidFoam::coreInputError
        (
            dict_, err, "The spheroid's parameters are not valid"
        );
    }
}


// ************************************************************************* //
