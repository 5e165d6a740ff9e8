/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | spheroidFoam: cancer spheroids in microchannels
   \\    /   O peration     | built on OpenFOAM: The Open Source CFD Toolbox
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
    Copyright (C) 2011-2017 OpenFOAM Foundation
    Copyright (C) 2019 OpenCFD Ltd.
    Copyright (C) 2026 spheroidFoam developers
    (derived from pimpleFoam of OpenFOAM v1912)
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

// Solve the momentum equation, with the immersed body force fB (a cell
// source, or with bodyForceFaceFlux a face flux: createBodyForce.H) and the
// spheroid's own terms (spheroidMomentumSource). An interior viscosity is
// the transport model's (spheroidMixture), inside turbulence->divDevReff

addProfiling(UEqn, "spheroidFoam::UEqn");

MRF.correctBoundaryVelocity(U);

tmp<fvVectorMatrix> tUEqn
(
    fvm::ddt(U) + fvm::div(phi, U)
  + MRF.DDt(U)
  + turbulence->divDevReff(U)
 ==
    fvOptions(U)
);
fvVectorMatrix& UEqn = tUEqn.ref();

if (!bodyForceFaceFlux)
{
    UEqn -= fB;     // i.e. UEqn == fB (fvMatrix: source += V fB)
}

// The spheroid's implicit drag and wall film (spheroidMomentumSource)
spheroid.addSup(UEqn);

UEqn.relax();

fvOptions.constrain(UEqn);

if (pimple.momentumPredictor())
{
    if (bodyForceFaceFlux)
    {
        solve
        (
            UEqn
         ==
            reconstructFaceFlux
            (
                (fvc::interpolate(fB) & mesh.Sf())
              - fvc::snGrad(p)*mesh.magSf()
            )
        );
    }
    else
    {
        solve(UEqn == -fvc::grad(p));
    }

    fvOptions.correct(U);
}

endProfiling(UEqn);
