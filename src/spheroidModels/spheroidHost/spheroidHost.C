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

#include "spheroidHost.H"
#include "spheroidEntryChecks.H"
#include "spheroidContinuation.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::spheroidHost::spheroidHost
(
    Time& runTime,
    const spheroidProperties& props,
    const dpd::ModelParameters& params,
    const dpd::TriMesh& reference,
    const bool attachLoad,
    const wordList& restartFiles
)
:
    runTime_(runTime),
    props_(props),
    params_(params),
    reference_(reference),
    load_(),
    model_(),
    restart_(false),
    lastStep_(0)
{
    try
    {
        model_.reset
        (
            new dpd::SpheroidModel(params_, reference_, props_.options())
        );
    }
    catch (const dpd::InputError& err)
    {
        spheroidFoam::coreInputError
        (
            props_.dict(), err, "Cannot build the DPD spheroid"
        );
    }

    load_ = spheroidLoad::New(props_.loadDict());
    load_->setUp(reference_.x, params_.units);
    if (attachLoad)
    {
        load_->attach(*model_);
    }
    Info<< "Load: " << load_->description().c_str() << nl;

    // After the input checks above: a bad entry is reported first
    restart_ =
        spheroidState::continues
        (
            runTime_, restartFiles,
            props_.body().empty() ? wordList() : wordList({props_.body()})
        );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::spheroidHost::createWriters
(
    const string& title,
    const List<string>& extraColumns
)
{
    vtk_.reset
    (
        new spheroidVtkWriter(runTime_, reference_, restart_, props_.body())
    );
    data_.reset
    (
        new spheroidDataWriter
        (
            runTime_, props_.camera(), props_.numPoints(), *load_, title,
            extraColumns, props_.body()
        )
    );
}


void Foam::spheroidHost::continueRun(const scalar dt)
{
    continueFromState
    (
        runTime_, props_.dict(), props_.options().seed, params_.prestress,
        dt, *model_, data_.get(), props_.body()
    );
}


void Foam::spheroidHost::setReference()
{
    if (data_)
    {
        data_->setReference(model_->shell(), model_->topology());
    }
}


Foam::spheroidState Foam::spheroidHost::currentState(const scalar dt) const
{
    return captureState(runTime_, *model_, data_.get(), dt);
}


void Foam::spheroidHost::writeState(const scalar dt) const
{
    currentState(dt).write(runTime_, params_.units, props_.body());
}


void Foam::spheroidHost::writeOutputs(const scalarList& extra)
{
    if (vtk_)
    {
        vtk_->write(runTime_, *model_, *load_);
        data_->write(runTime_, *model_, *load_, extra);
    }
}


void Foam::spheroidHost::writeRow(const scalarList& extra)
{
    if (data_)
    {
        data_->write(runTime_, *model_, *load_, extra);
    }
}


void Foam::spheroidHost::checkWritable() const
{
    checkWritableState(runTime_, *model_);
}


void Foam::spheroidHost::saveStep()
{
    lastX_ = model_->positions();
    lastV_ = model_->velocities();
    lastF_ = model_->forces();
    lastStep_ = model_->stepCount();
}


Foam::spheroidState Foam::spheroidHost::savedState
(
    const scalar t,
    const scalar dt
) const
{
    spheroidState s = currentState(dt);
    s.x = lastX_;
    s.v = lastV_;
    s.f = lastF_;
    s.step = lastStep_;
    s.time = t;
    return s;
}


void Foam::spheroidHost::restoreStep()
{
    model_->setState(lastX_, lastV_, lastF_, lastStep_);
}


// ************************************************************************* //
