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

Application
    spheroidFoam

Description
    Transient incompressible laminar/turbulent flow (pimpleFoam, static mesh)
    with an immersed body-force density that the DPD spheroid will spread
    onto the mesh:

        \f[
            \ddt{\vec{U}} + \div(\vec{U}\vec{U}) - \div\gvec{R}
          = - \grad p + \vec{f}_B + \vec{S}_U
        \f]

    \vartable
        \vec{f}_B | kinematic body force fB = (force per volume)/rho [m/s2]
    \endvartable

    The body force is the field fB: its uniform part is read from
    constant/bodyForceProperties; the immersed DPD spheroid
    (immersedSpheroid, from constant/spheroidProperties if present) adds
    its coupling force each step: before the PIMPLE loop it advances the
    spheroid over the step with u^n held and spreads the impulse its
    particles gave back (the noSlip, ibm or frictional coupling,
    src/spheroidCoupling).
    An interior viscosity is a viscosity model, transportModel
    spheroidMixture in constant/transportProperties: the mixture
    nu = nu_o (1 + (lambda - 1) I) of the spheroid's indicator I, which
    the turbulence model's (laminar: Stokes) divDevReff takes.

    At the end the CPU time per fluid step of the pressure-velocity
    solution, the interpolation, the spreading and the DPD sub-steps is
    printed.

    \heading Required fields
    \plaintable
        U       | Velocity [m/s]
        p       | Kinematic pressure, p/rho [m2/s2]
    \endplaintable

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pimpleControl.H"
#include "fvOptions.H"
#include "checkEntries.H"
#include "getEnum.H"
#include "checkControlDict.H"
#include "checkParallelLaunch.H"
#include "stopSignal.H"
#include "spheroidMomentumSource.H"
#include "reconstructFaceFlux.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient incompressible flow with an immersed-boundary body force"
        " (pimpleFoam-derived)."
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    spheroidFoam::checkParallelLaunch(args);
    spheroidFoam::checkControlDict(args);   // before Time divides by them
    #include "createTime.H"
    immersedSpheroidSet::checkStartTime(runTime);   // a write cut short
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "initContinuityErrs.H"
    #include "createFields.H"
    #include "CourantNo.H"
    #include "setInitialDeltaT.H"

    turbulence->validate();

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    // CPU time [s] of the pressure-velocity solution, for the summary
    scalar cpuPU = 0;

    const spheroidFoam::stopSignal stopRequest;

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        {
            addProfiling(spheroid, "spheroidFoam::spheroid");
            #include "updateBodyForce.H"
        }

        const scalar cpuPU0 = couplingPhaseTimes::cpuSeconds();

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            #include "UEqn.H"

            // --- Pressure corrector loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                laminarTransport.correct();
                turbulence->correct();
            }
        }

        cpuPU += couplingPhaseTimes::cpuSeconds() - cpuPU0;

        {
            addProfiling(report, "spheroidFoam::report");
            spheroid.report(U);
        }

        // SIGTERM/SIGINT: this step is written, then the run stops. The
        // spheroid writes last: its marker says the time is complete
        const label stopSig = stopRequest.received();
        stopSig ? runTime.writeNow() : runTime.write();

        {
            addProfiling(write, "spheroidFoam::spheroidWrite");
            spheroid.write();
        }

        runTime.printExecutionTime(Info);

        if (stopSig)
        {
            Info<< spheroidFoam::stopSignal::name(stopSig) << ": wrote t = "
                << runTime.timeName() << " s and stopped" << nl << endl;
            runTime.setEndTime(runTime.value());
        }
    }

    spheroid.summary(cpuPU);

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
