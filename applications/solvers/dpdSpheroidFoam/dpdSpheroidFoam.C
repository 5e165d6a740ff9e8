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

Application
    dpdSpheroidFoam

Group
    grpSpheroidFoamSolvers

Description
    The DPD spheroid alone, without fluid: the paper's compression
    experiment (sec. 2.7, results sec. 3) and the other load tests of the
    shell (poles, stretch). A triangulated viscoelastic shell of DPD
    particles around a DPD core (src/dpdCore), loaded by a run-time
    selectable spheroidLoad, advanced by velocity-Verlet.

    constant/spheroidProperties: the physical inputs (SI), the shape, the
    core, the load and the strain camera (see spheroidProperties.H).
    system/controlDict: start, end and write times in seconds; deltaT IS
    the DPD time step and must not exceed the stable step printed at
    start-up (FatalIOError otherwise).

    Output at every write time: the full state in \<time\>/spheroid/ (an
    exact restart with startFrom latestTime), the shell as VTK polydata in
    VTK/ with VTK/spheroid.vtp.series, and the observables in
    postProcessing/spheroid/\<startTime\>/ (spheroid.dat, outline/,
    shape/); SI units throughout (see dpdSpheroid.H).

Usage
    \b dpdSpheroidFoam [OPTIONS]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "dpdSpheroid.H"
#include "checkControlDict.H"
#include "checkParallelLaunch.H"
#include "stopSignal.H"

using namespace Foam;

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "The DPD spheroid under an external load, without fluid:"
        " the compression experiment of the paper (sec. 2.7, 3)."
    );
    argList::noParallel();

    #include "setRootCase.H"
    spheroidFoam::checkParallelLaunch(args);
    spheroidFoam::checkControlDict(args);
    #include "createTime.H"

    dpdSpheroid spheroid(runTime);

    const spheroidFoam::stopSignal stopRequest;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        spheroid.advance();

        // SIGTERM/SIGINT: this step is written, then the run stops. The
        // spheroid writes last: its marker says the time is complete
        const label stopSig = stopRequest.received();
        stopSig ? runTime.writeNow() : runTime.write();
        spheroid.write();
        spheroid.report();

        if (stopSig)
        {
            Info<< spheroidFoam::stopSignal::name(stopSig) << ": wrote t = "
                << runTime.timeName() << " s and stopped" << nl << endl;
            runTime.setEndTime(runTime.value());
        }
    }

    spheroid.summary();
    runTime.printExecutionTime(Info);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
