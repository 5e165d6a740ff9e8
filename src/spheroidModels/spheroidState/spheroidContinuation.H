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

Function
    Foam::captureState, Foam::continueFromState, Foam::checkWritableState

Description
    The restart of a DPD spheroid, shared by its hosts (dpdSpheroid,
    immersedSpheroid): the state of a running model, and a model continued
    from a written state. A continued run must be the one that was started:
    the seed and the prestress must be the case's, and a state that the
    model refuses (spheroidModel::setState) stops the run naming it; a
    different DPD step or start time is warned of.

SourceFiles
    spheroidContinuation.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidContinuation_H
#define spheroidContinuation_H

#include "spheroidState.H"
#include "spheroidDataWriter.H"
#include "spheroidModel.h"

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- The state of model at the current time of runTime; dt the DPD step [s],
//  data (or nullptr) the strain camera whose reference outline it keeps
spheroidState captureState
(
    const Time& runTime,
    const dpd::SpheroidModel& model,
    const spheroidDataWriter* data,
    const scalar dt
);

//- Continue model (and data's reference outline, if data) from the state
//  in the start time of runTime; dict is the case's spheroid dictionary
//  (its seed and prestress), dt the DPD step of this run [s], body the
//  body's name in a set (spheroidState::bodyDir)
spheroidState continueFromState
(
    const Time& runTime,
    const dictionary& dict,
    const std::uint64_t seed,
    const scalar prestress,
    const scalar dt,
    dpd::SpheroidModel& model,
    spheroidDataWriter* data,
    const word& body = word::null
);

//- Before a write: FatalError if the core has leaked out of the shell or a
//  position or force is not finite (the last written time then holds the
//  last good state)
void checkWritableState(const Time& runTime, const dpd::SpheroidModel& model);

} // End namespace Foam

#endif

// ************************************************************************* //
