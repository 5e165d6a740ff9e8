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

#include "spheroidMixture.H"
#include "spheroidEntryChecks.H"
#include "checkEntries.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"

#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(spheroidMixture, 0);
    addToRunTimeSelectionTable(viscosityModel, spheroidMixture, dictionary);
}
}

const Foam::word Foam::viscosityModels::spheroidMixture::indicatorName
(
    "spheroidIndicator"
);


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::viscosityModels::spheroidMixture::readCoeffs()
{
    const dictionary& dict = viscosityProperties_;
    const word coeffsName(typeName + "Coeffs");

    // A top-level nu would be read by nothing: the outer one is a coeff
    if (dict.found("nu", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'nu' of dictionary " << dict.name() << " is not read"
            << " with transportModel " << typeName << ": the outer fluid's"
            << " nu [m2/s] is " << coeffsName << "/nu"
            << exit(FatalIOError);
    }
    if (!dict.isDict(coeffsName))
    {
        FatalIOErrorInFunction(dict)
            << "Sub-dictionary '" << coeffsName << "' not found in dictionary "
            << dict.name() << ": transportModel " << typeName << " reads"
            << " there nu (the outer fluid's nu_o [m2/s]) and viscosityRatio"
            << " (lambda = nu_i/nu_o [-])"
            << exit(FatalIOError);
    }

    const dictionary& coeffs = dict.subDict(coeffsName);
    spheroidFoam::checkEntries(coeffs, {"nu", "viscosityRatio"});

    nu0_ = dimensionedScalar("nu", dimViscosity, coeffs);
    if (!std::isfinite(nu0_.value()) || !(nu0_.value() > 0))
    {
        FatalIOErrorInFunction(coeffs)
            << "Entry 'nu' = " << nu0_.value() << " [m2/s] in dictionary "
            << coeffs.name() << ": expected a finite value > 0 (water:"
            << " 1e-06 m2/s)"
            << exit(FatalIOError);
    }
    ratio_ = spheroidFoam::getPositive(coeffs, "viscosityRatio", "");
}


const Foam::volScalarField&
Foam::viscosityModels::spheroidMixture::indicator() const
{
    const volScalarField* I =
        U_.db().findObject<volScalarField>(indicatorName);
    if (!I)
    {
        FatalIOErrorInFunction(viscosityProperties_)
            << "Entry 'transportModel' " << typeName << " of dictionary "
            << viscosityProperties_.name() << " needs the spheroid's interior"
            << " indicator " << indicatorName << ", and there is no spheroid"
            << " (no constant/spheroidProperties, or a solver without one):"
            << " use transportModel Newtonian for the flow alone"
            << exit(FatalIOError);
    }
    return *I;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::spheroidMixture::spheroidMixture
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    viscosityModel(name, viscosityProperties, U, phi),
    nu0_("nu", dimViscosity, Zero),
    ratio_(1)
{
    readCoeffs();
}


// * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::spheroidMixture::nu() const
{
    return nu0_*(1 + (ratio_ - 1)*indicator());
}


Foam::tmp<Foam::scalarField>
Foam::viscosityModels::spheroidMixture::nu(const label patchi) const
{
    return nu0_.value()*(1 + (ratio_ - 1)*indicator().boundaryField()[patchi]);
}


bool Foam::viscosityModels::spheroidMixture::read
(
    const dictionary& viscosityProperties
)
{
    viscosityModel::read(viscosityProperties);
    readCoeffs();
    return true;
}


// ************************************************************************* //
