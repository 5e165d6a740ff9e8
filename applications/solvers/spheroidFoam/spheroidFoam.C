/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | spheroidFoam: cancer spheroids in microchannels
   \\    /   O peration     |
    \\  /    A nd           | Derived from pimpleFoam of OpenFOAM v1912
     \\/     M anipulation  | (ESI-OpenCFD), GPL-3.0-or-later
-------------------------------------------------------------------------------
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
    particles gave back (frictional or ibm coupling, src/spheroidCoupling).
    With a viscosityRatio != 1 the viscous term uses the mixture viscosity
    nu = nu_o (1 + (ratio - 1) I) of the spheroid's indicator I (laminar).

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
#include "immersedSpheroid.H"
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
    #include "createTime.H"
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

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "updateBodyForce.H"

        const scalar cpuPU0 = immersedSpheroid::cpuSeconds();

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

        cpuPU += immersedSpheroid::cpuSeconds() - cpuPU0;

        if (spheroid)
        {
            spheroid->report(U);
        }

        runTime.write();

        if (spheroid)
        {
            spheroid->write();
        }

        runTime.printExecutionTime(Info);
    }

    if (spheroid)
    {
        spheroid->summary(cpuPU);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
