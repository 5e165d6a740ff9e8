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

// The immersed DPD spheroid (none without constant/spheroidProperties) and
// its terms of the momentum equation: the spread force in fB, an implicit
// drag, the wall film and, for transportModel spheroidMixture, the interior
// indicator that model's nu follows (spheroidMomentumSource)

spheroidMomentumSource spheroid(runTime, mesh, laminarTransport);
