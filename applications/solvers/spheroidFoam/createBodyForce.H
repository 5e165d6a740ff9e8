// The kinematic body force fB [m/s2] of the momentum equation: a uniform
// part from constant/bodyForceProperties (optional file) plus, later, the
// forces the immersed spheroid spreads onto the mesh.

IOdictionary bodyForceProperties
(
    IOobject
    (
        "bodyForceProperties",
        runTime.constant(),
        mesh,
        IOobject::READ_IF_PRESENT,
        IOobject::NO_WRITE
    )
);

// Entries this file may hold: anything else is a typo, and a silently
// ignored typo in a forcing term is a wrong result.
Foam::spheroidFoam::checkEntries(bodyForceProperties, {"uniform"});

const dimensionedVector uniformBodyForce
(
    "uniform",
    dimAcceleration,
    bodyForceProperties.lookupOrDefault<vector>("uniform", Zero)
);
Info<< "Uniform body force " << uniformBodyForce.value() << " [m/s2]" << nl
    << endl;

volVectorField fB
(
    IOobject
    (
        "fB",
        runTime.timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    ),
    mesh,
    uniformBodyForce
);

// How fB enters the pressure-velocity coupling: system/fvSolution, PIMPLE
// entry `bodyForce` (default cellSource)
//   cellSource  a source of UEqn (pimpleFoam + fvOptions' way)
//   faceFlux    a face flux beside the pressure's, reconstructed to the cells
//               (buoyantPimpleFoam's force-balanced form): a spread membrane
//               force that a pressure jump balances leaves no spurious
//               velocity through the membrane. tutorials/capsuleShear: D12
//               7 % above R&P at Ca 0.05 instead of 13 %. The cell values
//               come from reconstructFaceFlux.H (not fvc::reconstruct).
const word bodyForceForm
(
    pimple.dict().lookupOrDefault<word>("bodyForce", "cellSource")
);
if (bodyForceForm != "cellSource" && bodyForceForm != "faceFlux")
{
    FatalIOErrorInFunction(pimple.dict())
        << "PIMPLE entry 'bodyForce " << bodyForceForm << "': expected"
        << " cellSource (default) or faceFlux" << exit(FatalIOError);
}
const bool bodyForceFaceFlux(bodyForceForm == "faceFlux");
Info<< "Body force fB as a " << bodyForceForm << nl << endl;
