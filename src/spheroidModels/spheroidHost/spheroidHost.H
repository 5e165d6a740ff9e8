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
    Foam::spheroidHost

Description
    The DPD spheroid of a case as its host applications hold it
    (dpdSpheroid, immersedSpheroid): the dpd::SpheroidModel built on a
    reference shell from constant/spheroidProperties, its load, whether the
    start time holds a state to continue (spheroidState::continues), the
    VTK and spheroid.dat writers, the continuation of that state
    (continueFromState), the state written at write times with its leak
    check (checkWritableState), and the state at the start of a step, kept
    to be written if the step fails.

Usage
    \verbatim
    spheroidHost host(runTime, props, params, reference, true, {});
    host.createWriters(title);          // where the outputs are written
    if (host.restart()) host.continueRun(dt); else host.setReference();
    host.saveStep();  ...  host.model().step();
    \endverbatim

SourceFiles
    spheroidHost.C

\*---------------------------------------------------------------------------*/

#ifndef spheroidHost_H
#define spheroidHost_H

#include "spheroidProperties.H"
#include "spheroidLoad.H"
#include "spheroidState.H"
#include "spheroidVtkWriter.H"
#include "spheroidDataWriter.H"

#include "Time.H"
#include "autoPtr.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class spheroidHost Declaration
\*---------------------------------------------------------------------------*/

class spheroidHost
{
    // Private Data

        //- The case's time and constant/spheroidProperties
        Time& runTime_;
        const spheroidProperties& props_;

        //- Model parameters (model units)
        const dpd::ModelParameters params_;

        //- The reference shell (model units)
        const dpd::TriMesh reference_;

        //- The load, the model
        autoPtr<spheroidLoad> load_;
        std::unique_ptr<dpd::SpheroidModel> model_;

        //- Does the start time hold a state to continue?
        bool restart_;

        //- Outputs (where createWriters was called)
        std::unique_ptr<spheroidVtkWriter> vtk_;
        std::unique_ptr<spheroidDataWriter> data_;

        //- The state at the start of the current step
        dpd::Points lastX_, lastV_, lastF_;
        std::uint64_t lastStep_;


public:

    // Constructors

        //- Build the model on reference [model units] with params; the load
        //  attached to the model if attachLoad (else its owner adds it);
        //  restartFiles the host's own files in <time>/spheroid
        spheroidHost
        (
            Time& runTime,
            const spheroidProperties& props,
            const dpd::ModelParameters& params,
            const dpd::TriMesh& reference,
            const bool attachLoad,
            const wordList& restartFiles
        );

        //- No copy construct
        spheroidHost(const spheroidHost&) = delete;

        //- No copy assignment
        void operator=(const spheroidHost&) = delete;


    // Member Functions

        //- The model
        dpd::SpheroidModel& model()
        {
            return *model_;
        }

        //- The model
        const dpd::SpheroidModel& model() const
        {
            return *model_;
        }

        //- The load
        spheroidLoad& load()
        {
            return *load_;
        }

        //- The load
        const spheroidLoad& load() const
        {
            return *load_;
        }

        //- Model parameters
        const dpd::ModelParameters& params() const
        {
            return params_;
        }

        //- Does the run continue a written state?
        bool restart() const
        {
            return restart_;
        }

        //- The spheroid.dat writer, or nullptr where there is none
        spheroidDataWriter* data()
        {
            return data_.get();
        }

        //- Create the VTK and spheroid.dat writers, with the header title
        //  of spheroid.dat and the descriptions of extra columns
        void createWriters
        (
            const string& title,
            const List<string>& extraColumns = List<string>()
        );

        //- Continue the written state of the start time, dt the DPD step
        //  [s] of this run
        void continueRun(const scalar dt);

        //- A fresh start: the outline's reference from the shell now
        void setReference();

        //- The state now, dt the DPD step [s]
        spheroidState currentState(const scalar dt) const;

        //- Write the state now, dt the DPD step [s]
        void writeState(const scalar dt) const;

        //- Write the VTK file and a row of spheroid.dat, with the values of
        //  the extra columns (where the writers are)
        void writeOutputs(const scalarList& extra = scalarList());

        //- A row of spheroid.dat only (where the writers are)
        void writeRow(const scalarList& extra = scalarList());

        //- At a write time, before writing: the leak and finite checks
        void checkWritable() const;

        //- Keep the state at the start of the step
        void saveStep();

        //- The state kept by saveStep, at time t [s], dt the DPD step [s]
        spheroidState savedState(const scalar t, const scalar dt) const;

        //- Put the model back to the state kept by saveStep
        void restoreStep();

        //- The step count kept by saveStep
        std::uint64_t savedStepCount() const
        {
            return lastStep_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
