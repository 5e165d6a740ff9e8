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

Class
    Foam::viscosityModels::spheroidMixture

Description
    The kinematic viscosity of a fluid whose immersed spheroid (or capsule)
    holds a liquid of another viscosity, the mixture of front tracking
    (Tryggvason et al. 2001, J. Comput. Phys. 169:708):
        nu = nu_o (1 + (lambda - 1) I),   lambda = nu_i/nu_o,
    I the spheroid's interior indicator: 1 inside, 0 outside, a smoothed
    Heaviside of the distance to the membrane over the kernel's width
    (Sussman, Smereka & Osher 1994, J. Comput. Phys. 114:146). I is the
    field spheroidIndicator that spheroidMomentumSource registers and
    updates each fluid step; nu is computed from it wherever it is used,
    so every momentum equation of a step sees that step's indicator.

Usage
    constant/transportProperties:
    \verbatim
    transportModel  spheroidMixture;

    spheroidMixtureCoeffs
    {
        nu              1e-06;      // outer fluid nu_o [m2/s]
        viscosityRatio  5;          // lambda = nu_i/nu_o [-]
    }

    rho             1000;           // [kg/m3] (required with a spheroid)
    \endverbatim
    \table
        Property       | Description                      | Required | Default
        nu             | outer kinematic viscosity nu_o [m2/s] | yes |
        viscosityRatio | inner/outer viscosity lambda [-], > 0 | yes |
    \endtable
    It needs constant/spheroidProperties (no spheroid: no indicator, a
    FatalIOError). The laminar Stokes model's divDevReff then takes the
    mixture's stress; a turbulence model adds its nut to it.

SourceFiles
    spheroidMixture.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidMixture_H
#define spheroidMixture_H

#include "viscosityModel.H"
#include "dimensionedScalar.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                       Class spheroidMixture Declaration
\*---------------------------------------------------------------------------*/

class spheroidMixture
:
    public viscosityModel
{
    // Private Data

        //- Outer kinematic viscosity nu_o [m2/s]
        dimensionedScalar nu0_;

        //- Inner/outer viscosity ratio lambda [-]
        scalar ratio_;


    // Private Member Functions

        //- Read and check the coefficients
        void readCoeffs();

        //- The spheroid's indicator (FatalIOError if there is none)
        const volScalarField& indicator() const;


public:

    //- Runtime type information
    TypeName("spheroidMixture");


    // Static Data

        //- Name of the indicator field (spheroidMomentumSource's)
        static const word indicatorName;


    // Constructors

        //- Construct from components
        spheroidMixture
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~spheroidMixture() = default;


    // Member Functions

        //- Outer kinematic viscosity nu_o [m2/s]
        scalar outerViscosity() const
        {
            return nu0_.value();
        }

        //- The mixture viscosity of the current indicator [m2/s]
        virtual tmp<volScalarField> nu() const;

        //- The mixture viscosity on a patch [m2/s]
        virtual tmp<scalarField> nu(const label patchi) const;

        //- Nothing to do: nu() follows the indicator
        virtual void correct()
        {}

        //- Re-read the coefficients from transportProperties
        virtual bool read(const dictionary& viscosityProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
