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
    The immersed spheroids' terms of the momentum equation, as one object
    the way an fvOption adds its Su + fvm::Sp: the spread coupling force in
    the body force fB, the implicit part of a fluid-side drag
    beta (U - U^n), the wall film's sink beta_w U - S_w and, with
    transportModel spheroidMixture in constant/transportProperties, the
    spheroid's interior indicator I (the field spheroidIndicator) from
    which that viscosity model computes nu = nu_o (1 + (lambda - 1) I).
    Several bodies (immersedSpheroidSet) add their terms up. Without
    constant/spheroidProperties it holds nothing and adds nothing.

Usage
    \verbatim
    spheroidMomentumSource spheroid(runTime, mesh, laminarTransport);
    spheroid.correct(U, fB);                     // before the PIMPLE loop
    ... + turbulence->divDevReff(U)              // nu of the new indicator
    spheroid.addSup(UEqn);
    \endverbatim

SourceFiles
    spheroidMomentumSource.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidMomentumSource_H
#define spheroidMomentumSource_H

#include "immersedSpheroidSet.H"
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

        //- The spheroids (null without constant/spheroidProperties)
        autoPtr<immersedSpheroidSet> spheroid_;

        //- A body's share of a field, summed over the bodies
        autoPtr<volScalarField> work_;

        //- Implicit drag coefficient beta [1/s] (implicitFluidDrag)
        autoPtr<volScalarField> dragCoeff_;

        //- Wall film: coefficient beta_w [1/s] and source S_w [m/s2]
        autoPtr<volScalarField> wallFilmCoeff_;
        autoPtr<volVectorField> wallFilmSource_;

        //- Indicator of the interior (transportModel spheroidMixture)
        autoPtr<volScalarField> indicator_;


public:

    // Constructors

        //- From the case; transportProperties (its transportModel)
        spheroidMomentumSource
        (
            Time& runTime,
            const fvMesh& mesh,
            const dictionary& transportProperties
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
        //  its force to fB [m/s2] and update the drag, film and interior
        //  indicator of this step
        void correct(const volVectorField& U, volVectorField& fB);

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
