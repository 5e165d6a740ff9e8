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
    Foam::spheroidMomentumSource

Description
    The immersed spheroid's terms of the momentum equation, as one object
    the way an fvOption adds its Su + fvm::Sp: the spread coupling force in
    the body force fB, the implicit part of a fluid-side drag
    beta (U - U^n), the wall film's sink beta_w U - S_w and, with a
    viscosityRatio != 1, the viscous stress of the mixture viscosity
    nu = nu_o (1 + (ratio - 1) I), I the spheroid's indicator (laminar).
    Without constant/spheroidProperties it holds nothing and adds nothing.

Usage
    \verbatim
    spheroidMomentumSource spheroid(runTime, mesh, *turbulence, nu);
    spheroid.correct(U, fB, nu);                 // before the PIMPLE loop
    ... + (spheroid.mixtureViscosity() ? spheroid.divDevReff(U)
                                       : turbulence->divDevReff(U))
    spheroid.addSup(UEqn);
    \endverbatim

SourceFiles
    spheroidMomentumSource.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidMomentumSource_H
#define spheroidMomentumSource_H

#include "immersedSpheroid.H"
#include "fvMatrices.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class spheroidMomentumSource Declaration
\*---------------------------------------------------------------------------*/

class spheroidMomentumSource
{
    // Private Data

        //- The spheroid (null without constant/spheroidProperties)
        autoPtr<immersedSpheroid> spheroid_;

        //- Implicit drag coefficient beta [1/s] (implicitFluidDrag)
        autoPtr<volScalarField> dragCoeff_;

        //- Wall film: coefficient beta_w [1/s] and source S_w [m/s2]
        autoPtr<volScalarField> wallFilmCoeff_;
        autoPtr<volVectorField> wallFilmSource_;

        //- Indicator of the interior and mixture viscosity [m2/s]
        autoPtr<volScalarField> indicator_;
        autoPtr<volScalarField> nuMix_;


public:

    // Constructors

        //- From the case; turbulenceProperties (its simulationType) and
        //  the outer fluid's viscosity nu [m2/s]
        spheroidMomentumSource
        (
            Time& runTime,
            const fvMesh& mesh,
            const dictionary& turbulenceProperties,
            const volScalarField& nu
        );

        //- No copy construct
        spheroidMomentumSource(const spheroidMomentumSource&) = delete;


    // Member Functions

        //- Is there a spheroid?
        bool valid() const
        {
            return spheroid_.valid();
        }

        //- Advance the spheroid over the fluid step (U = u^n held), add
        //  its force to fB [m/s2] and update the drag, film and mixture
        //  viscosity of this step; nu the outer viscosity [m2/s]
        void correct
        (
            const volVectorField& U,
            volVectorField& fB,
            const volScalarField& nu
        );

        //- Does the viscous term take the mixture viscosity?
        bool mixtureViscosity() const
        {
            return nuMix_.valid();
        }

        //- The laminar stress of the mixture viscosity (the form of the
        //  laminar Stokes model's divDevReff with nu variable)
        tmp<fvVectorMatrix> divDevReff(volVectorField& U) const;

        //- Add the implicit drag and the wall film to UEqn
        void addSup(fvVectorMatrix& UEqn) const;

        //- After the step: the momentum balance and wall contact rows
        void report(const volVectorField& U) const;

        //- At a write time, after runTime.write(): the spheroid's files
        void write();

        //- The CPU time per step of the phases, cpuPU that of the
        //  pressure-velocity solution [s, total]
        void summary(const scalar cpuPU) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
