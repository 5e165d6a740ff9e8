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

#include "immersedSpheroid.H"
#include "surfaceFields.H"
#include "spheroidEntryChecks.H"
#include "checkEntries.H"
#include "spheroidContinuation.H"
#include "IOdictionary.H"
#include "vectorIOField.H"

#include "derivedProperties.h"
#include "shapeObservables.h"

#include <chrono>
#include <cmath>
#include <ctime>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(immersedSpheroid, 0);
}

namespace
{
    // Top-level entries of constant/spheroidProperties read here
    // (viscosityRatio: only to say where it moved)
    const Foam::wordList immersedEntries
    ({
        "centre", "velocity", "kernel", "coupling", "wall", "viscosityRatio"
    });
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::immersedSpheroid::readControls()
{
    using namespace spheroidFoam;

    // rho: the solver is kinematic, the spheroid's forces are in N
    IOdictionary transport
    (
        IOobject
        (
            "transportProperties",
            runTime_.constant(),
            mesh_,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    if (!transport.found("rho", keyType::LITERAL))
    {
        FatalIOErrorInFunction(transport)
            << "Entry 'rho' [kg/m3] not found in dictionary "
            << transport.name() << ": the fluid density is required when"
            << " constant/spheroidProperties exists (the spheroid's forces"
            << " [N] enter the kinematic momentum equation as f/rho)"
            << exit(FatalIOError);
    }
    rho_ = getInRange(transport, "rho", 0, 1e5, true, false, "kg/m^3");

    // nu [m2/s] of a Newtonian fluid (of spheroidMixture: the outer one):
    // the frictional coupling's fluid-side bound (fluidDrag), the wall
    // film's mu; other viscosity models use the inertial bound
    nu_ = 0;
    const word transportModel(transport.get<word>("transportModel"));
    if (transportModel == "Newtonian")
    {
        nu_ = dimensionedScalar("nu", dimViscosity, transport).value();
    }
    else if (transportModel == "spheroidMixture")
    {
        nu_ = dimensionedScalar
        (
            "nu", dimViscosity, transport.subDict(transportModel + "Coeffs")
        ).value();
    }

    const dictionary& dict = props_.dict();
    if (dict.found("viscosityRatio", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'viscosityRatio' of dictionary " << dict.name()
            << " has moved to constant/transportProperties: transportModel"
            << " spheroidMixture; spheroidMixtureCoeffs { nu <outer nu [m2/s]>;"
            << " viscosityRatio <nu_i/nu_o>; } (remove it here; Newtonian"
            << " for a ratio of 1)"
            << exit(FatalIOError);
    }

    // The DPD step: deltaT/nSub, below the stable step
    deltaT_ = runTime_.deltaTValue();
    const dpd::ModelParameters p0 = props_.modelParameters(-1);
    const dpd::TimeStepEstimate est = dpd::estimateTimeStep(p0);
    const dpd::UnitScaling& u = p0.units;
    const scalar stable = u.timeToSI(est.stable);

    const dictionary& cd = dict.subOrEmptyDict("coupling");
    const label nMin = label(std::ceil(deltaT_/stable*(1 - 1e-12)));
    nSub_ = getLabelOrDefault(cd, "nSubSteps", nMin, 1);
    if (nSub_ < nMin)
    {
        FatalIOErrorInFunction(cd)
            << "Entry 'nSubSteps' = " << nSub_ << " in " << cd.name()
            << " gives a DPD step deltaT/nSubSteps = " << deltaT_/nSub_
            << " s above the stable DPD step " << stable << " s (timeStepSafety "
            << est.safety << " x the limit of the " << est.limitingTerm.c_str()
            << "): use nSubSteps >= " << nMin
            << exit(FatalIOError);
    }
    params_ = props_.modelParameters(u.timeToModel(deltaT_/nSub_));

    Info<< nl << dpd::derivedPropertiesTable(params_).c_str() << nl
        << "Fluid step deltaT = " << deltaT_ << " s = " << nSub_
        << " DPD sub-steps of " << deltaT_/nSub_ << " s (stable DPD step "
        << stable << " s)" << nl;
}


void Foam::immersedSpheroid::createModel()
{
    const dictionary& dict = props_.dict();
    const dpd::UnitScaling& units = params_.units;
    const scalar L = units.length();
    const word startName = runTime_.timeName();

    // The reference shell with its vertex centroid at the centre
    const vector c(dict.get<vector>("centre", keyType::LITERAL));
    reference_ = props_.shell();
    const dpd::Vec3 shift =
        dpd::Vec3(c.x(), c.y(), c.z())/L - dpd::centroid(reference_.x);
    reference_.x.colwise() += shift;

    try
    {
        model_.reset
        (
            new dpd::SpheroidModel(params_, reference_, props_.options())
        );
    }
    catch (const dpd::InputError& err)
    {
        spheroidFoam::coreInputError(dict, err, "Cannot build the DPD spheroid");
    }

    load_ = spheroidLoad::New(props_.loadDict());
    load_->setUp(reference_.x, units);
    // Not attached: the coupling's callback below adds the load itself
    // (before the coupling force, so that ibm passes it on to the fluid)
    Info<< "Load: " << load_->description().c_str() << nl;

    // After the input checks above: a bad entry is reported first
    const bool restart = spheroidState::continues(runTime_, {"coupling"});

    const label nv = model_->numShell();
    Fc_.setZero(3, nv);
    J_.setZero(3, nv);
    u_.setZero(3, nv);

    if (Pstream::master())
    {
        OStringStream title;
        title
            << "spheroidFoam, case " << runTime_.caseName() << ": " << nv
            << " shell vertices, " << model_->numCore() << " core particles,"
            << " deltaT " << deltaT_ << " s = " << nSub_ << " DPD steps, seed "
            << label(props_.options().seed);
        vtk_.reset(new spheroidVtkWriter(runTime_, reference_, restart));

        data_.reset
        (
            new spheroidDataWriter
            (
                runTime_, props_.camera(), props_.numPoints(), *load_,
                title.str(), fluxColumns()
            )
        );
        momentumDat_.reset
        (
            new OFstream(outputFile("momentum.dat"))
        );
        momentumDat_->precision(17);
        *momentumDat_
            << "# momentum.dat: the particles' momentum balance over each fluid"
            << " step [kg m/s], SI" << nl
            << "# P(t) - P(t - deltaT) = Jfluid + Jext to round-off: Jfluid the"
            << " impulse the fluid gave the particles (it received -Jfluid),"
            << " Jext that of the walls and the load" << nl
            << "# P counts the shell only where it carries momentum (not with"
            << " ibm's massless markers)" << nl
            << "# time Px Py Pz JfluidX JfluidY JfluidZ JextX JextY JextZ" << nl;

        balanceDat_.reset
        (
            new OFstream(outputFile("balance.dat"))
        );
        balanceDat_->precision(17);
        *balanceDat_
            << "# balance.dat: after each fluid step, SI: the momentum of the"
            << " fluid (rho sum U V) and of the particles [kg m/s], and the"
            << " coupling's force on the fluid [N]" << nl
            << "# time fluidPx fluidPy fluidPz particlesPx particlesPy"
            << " particlesPz totalPx totalPy totalPz forceX forceY forceZ"
            << nl;
    }

    if (!restart)
    {
        const vector v0
        (
            dict.getOrDefault<vector>("velocity", Zero, keyType::LITERAL)
        );
        if (mag(v0) > 0)
        {
            dpd::Points v = model_->velocities();
            v.colwise() += dpd::Vec3(v0.x(), v0.y(), v0.z())/units.velocityToSI(1);
            model_->setState
            (
                model_->positions(), v, model_->forces(), model_->stepCount()
            );
        }
        return;
    }

    continueFromState
    (
        runTime_, dict, props_.options().seed, params_.prestress,
        deltaT_/nSub_, *model_, data_.get()
    );
}


Foam::fileName Foam::immersedSpheroid::outputFile(const word& name) const
{
    return
        runTime_.globalPath()/"postProcessing"/"spheroid"
       /runTime_.timeName(runTime_.startTime().value())/name;
}


void Foam::immersedSpheroid::writeSetup
(
    const scalar Kf,
    const scalar MfByDeltaT
) const
{
    if (!Pstream::master())
    {
        return;
    }
    OFstream os(outputFile("setup.dat"));
    os.precision(17);
    os  << "# setup.dat: derived set-up values of the coupled run, SI"
        << nl << "# name value unit" << nl
        << "fluidStiffness " << Kf << " kg/s" << nl
        << "fluidMassByDeltaT " << MfByDeltaT << " kg/s" << nl;
    if (wall_.valid() && wall_->lubricated())
    {
        const scalarList s(wall_->filmSetup());
        os  << "filmActsOnFluid " << label(wallFilmOnFluid()) << " -" << nl
            << "filmViscosity " << s[0] << " Pa.s" << nl
            << "filmMinGap " << s[1] << " m" << nl
            << "filmMaxGap " << s[2] << " m" << nl
            << "wallCellDistanceMin " << s[3] << " m" << nl
            << "wallCellDistanceMax " << s[4] << " m" << nl;
    }
}


Foam::tmp<Foam::pointField> Foam::immersedSpheroid::shellPoints() const
{
    const dpd::Points& x = model_->positions();
    const scalar L = params_.units.length();
    tmp<pointField> tX(new pointField(model_->numShell()));
    pointField& X = tX.ref();
    forAll(X, i)
    {
        X[i] = point(L*x(0, i), L*x(1, i), L*x(2, i));
    }
    return tX;
}


Foam::spheroidState Foam::immersedSpheroid::currentState() const
{
    return captureState(runTime_, *model_, data_.get(), deltaT_/nSub_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::immersedSpheroid::immersedSpheroid(Time& runTime, const fvMesh& mesh)
:
    runTime_(runTime),
    mesh_(mesh),
    props_(runTime, immersedEntries),
    rho_(0),
    deltaT_(0),
    nSub_(1),
    params_(),
    reference_(),
    active_(false),
    lastStep_(0),
    Fext_(dpd::Vec3::Zero()),
    lastFext_(dpd::Vec3::Zero()),
    rowTime_(0),
    rowSteps_(0),
    cpuInterp_(0),
    cpuDpd_(0),
    cpuSpread_(0),
    wallClock_(0),
    nSteps_(0)
{
    const dictionary& dict = props_.dict();
    if (!dict.found("centre", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'centre' (x y z) [m], the initial centroid of the shell,"
            << " not found in dictionary " << dict.name()
            << exit(FatalIOError);
    }

    readControls();
    createModel();

    const label nv = model_->numShell();
    const pointField X(shellPoints());

    // Walls first (the clearer message), then the mesh (the stencil refuses
    // markers outside it, naming them)
    if (dict.found("wall", keyType::LITERAL))
    {
        wall_.reset
        (
            new spheroidWallContact
            (
                mesh_, dict.subDict("wall"), params_, rho_*nu_,
                model_->shell().tri, props_.options().seed
            )
        );
        wall_->check(X);

        if (Pstream::master())
        {
            wallDat_.reset
            (
                new OFstream(outputFile("wall.dat"))
            );
            wallDat_->precision(17);
            *wallDat_
                << "# wall.dat: after each fluid step, SI: the shell's"
                << " nearest vertex-wall distance [m], the vertices in the"
                << " contact range, the wall film's force on the fluid [N]"
                << " and the vertices it acts under (0 without a film)" << nl
                << "# time distance inRange filmForceX filmForceY filmForceZ"
                << " filmVertices" << nl;
        }
    }

    stencil_.reset(new immersedBoundaryStencil(mesh_, dict));
    stencil_->update(X);

    // Mean edge length of the shell [m] against the kernel width
    {
        const dpd::MeshTopology& topo = model_->topology();
        scalar sum = 0;
        for (const auto& e : topo.edges)
        {
            sum += mag(X[e.i] - X[e.j]);
        }
        const scalar ds = sum/max(label(topo.edges.size()), label(1));
        Info<< "Shell: " << nv << " vertices, mean edge length " << ds
            << " m; kernel " << stencil_->kernel().type() << ", width h from "
            << gMin(stencil_->h()) << " to " << gMax(stencil_->h()) << " m"
            << nl;
        stencil_->checkSpacing(ds);
    }

    invA_ = inverseMomentumDiagonal();
    const scalar Mf = fluidMass();
    Info<< "Fluid mass dragged by a shell vertex (all moving together): "
        << Mf << " kg; DPD shell vertex mass "
        << params_.units.massToSI(params_.vertexMass)
        << " kg, core particle mass " << params_.units.massToSI(params_.mass)
        << " kg" << nl;

    const scalar Kf = fluidDrag();
    Info<< "Fluid-side stiffness of the coupling (force per velocity change"
        << " in one fluid step, all vertices together): " << Kf << " kg/s"
        << " (inertia alone, M_f/deltaT: " << Mf/deltaT_ << " kg/s)" << nl;
    writeSetup(Kf, Mf/deltaT_);

    spheroidCouplingContext ctx
    {
        params_, nv, deltaT_, Mf, Kf, props_.options().seed,
        props_.options().lambda
    };
    coupling_ = spheroidCoupling::New(dict.subOrEmptyDict("coupling"), ctx);
    Info<< "Coupling: " << coupling_->description().c_str() << nl;

    // Restart: the coupling's state
    const word startName = runTime_.timeName();
    if (spheroidState::found(runTime_, startName))
    {
        IOdictionary cs
        (
            IOobject
            (
                "coupling", startName, spheroidState::dirName, runTime_,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            )
        );
        const List<vector> F(cs.get<List<vector>>("couplingForce"));
        if (F.size() != nv)
        {
            FatalIOErrorInFunction(cs)
                << F.size() << " coupling forces in " << cs.name() << ", "
                << nv << " shell vertices expected" << exit(FatalIOError);
        }
        forAll(F, i)
        {
            Fc_.col(i) = dpd::Vec3(F[i].x(), F[i].y(), F[i].z());
        }
        // (a diagnostic of momentum.dat: zero in states that predate it)
        const vector Fe(cs.lookupOrDefault<vector>("externalForce", Zero));
        Fext_ = dpd::Vec3(Fe.x(), Fe.y(), Fe.z());
        coupling_->readState(cs);
    }
    else
    {
        if (data_)
        {
            data_->setReference(model_->shell(), model_->topology());
        }
        writeAll();
        spheroidState::markComplete(runTime_);
    }

    model_->setExternalForce
    (
        [this](const dpd::Points& x, const dpd::Points& v, double, dpd::Points& f)
        {
            if (!active_) return;
            const label nv = model_->numShell();
            const dpd::Vec3 before = f.leftCols(nv).rowwise().sum();
            load_->addForce(x, nv, f);
            if (wall_.valid())
            {
                const auto t0 = std::chrono::steady_clock::now();
                wall_->addForces(x, v, nv, model_->stepCount(), f);
                wallClock_ +=
                    std::chrono::duration<double>
                    (
                        std::chrono::steady_clock::now() - t0
                    ).count();
            }
            Fext_ = dpd::Vec3(f.leftCols(nv).rowwise().sum()) - before;
            coupling_->force(x, v, model_->stepCount(), u_, f, Fc_);
        }
    );

    uSI_.setSize(nv, Zero);
    FfluidSI_.setSize(nv, Zero);
    rowX_ = model_->positions().leftCols(nv);
    rowTime_ = runTime_.value();
    if (momentumDat_)
    {
        const vector P = momentum();
        *momentumDat_
            << runTime_.value() << ' ' << P.x() << ' ' << P.y() << ' '
            << P.z() << " 0 0 0 0 0 0" << nl;
    }
    Info<< endl;
}


void Foam::immersedSpheroid::checkStartTime(const Time& runTime)
{
    const fileName file
    (
        runTime.globalPath()/runTime.constant()/"spheroidProperties"
    );
    if (isFile(file) || isFile(file + ".gz"))
    {
        spheroidState::continues(runTime, {"coupling"});
    }
}


Foam::autoPtr<Foam::immersedSpheroid> Foam::immersedSpheroid::New
(
    Time& runTime,
    const fvMesh& mesh
)
{
    // (the case's constant/, also for processor directories)
    IOobject io
    (
        "spheroidProperties", runTime.constant(), runTime,
        IOobject::MUST_READ, IOobject::NO_WRITE, false
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        // A file that exists but is not a dictionary is a mistake, not a
        // case without a spheroid (the undecomposed case's, in parallel)
        const fileName file
        (
            runTime.globalPath()/runTime.constant()/"spheroidProperties"
        );
        if (isFile(file) || isFile(file + ".gz"))
        {
            FatalErrorInFunction
                << "Cannot read " << file << " as an OpenFOAM dictionary:"
                << " expected a FoamFile header with class dictionary and"
                << " object spheroidProperties, then the entries. Fix the file"
                << " (foamDictionary " << file << " shows the problem), or"
                << " remove it to run the flow without a spheroid"
                << exit(FatalError);
        }
        Info<< "No constant/spheroidProperties: no spheroid" << nl << endl;
        return nullptr;
    }
    return autoPtr<immersedSpheroid>(new immersedSpheroid(runTime, mesh));
}


Foam::immersedSpheroid::~immersedSpheroid()
{}


// ************************************************************************* //
