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
    Foam::immersedSpheroid

Description
    The DPD spheroid immersed in the fluid of spheroidFoam: the
    dpd::SpheroidModel built from constant/spheroidProperties (as
    dpdSpheroidFoam's), advanced over each fluid step deltaT in
    n_sub = ceil(deltaT/dt_stable) DPD sub-steps with u^n held at the shell
    vertices; the impulse J_i the particles received from the fluid is
    given back, fB += spread(-J_i/deltaT)/rho, so that the momentum of
    fluid + particles is conserved exactly by the transfer. The coupling
    force is the run-time selected spheroidCoupling (noSlip, frictional or
    ibm), with the optional spheroidWallContact. SI outside, model units
    inside (dpd::UnitScaling).

    It owns, each in its own class: immersedBoundaryStencil,
    immersedFluidResponse (the fluid's stiffness at the vertices),
    immersedSpheroidFiles (the per-step data files), membraneFluxMeter
    (the flux through the membrane) and couplingPhaseTimes (the profile).

    \verbatim
    autoPtr<immersedSpheroid> spheroid(immersedSpheroid::New(runTime, mesh));
    ++runTime;
    spheroid->correct(U, fB);       // before the PIMPLE loop
    spheroid->report(U);            // after it: the momentum balance
    runTime.write();
    spheroid->write();              // state, VTK, dat, cloud
    \endverbatim

    A named body of a set (immersedSpheroidSet) is built from its own
    dictionary and the set's number of sub-steps; it writes under its name
    (spheroidState::bodyDir, spheroidDataWriter::outputDir), and its
    owner advances it in phases (beginStep, subStep, endSubSteps,
    spreadForce), marks the written times complete and writes the cloud.

    Restart: \<time\>/spheroid/ holds the model state (spheroidState) and
    the file \c coupling (the last coupling force and the coupling's own
    state): a run started from a written time continues the spheroid
    exactly. A DPD instability stops the run after writing the start of the
    failed fluid step (fluid and spheroid) as a time directory.

Usage
    constant/spheroidProperties: the entries of spheroidProperties (the
    dpdSpheroidFoam format; \c load may be \c none) and:
    \verbatim
    centre          (0 0 0);        // initial vertex centroid [m]
    velocity        (0 0 0);        // initial velocity of all particles [m/s]
    kernel          peskin4;        // peskin4 | cosine4 | roma3 | linear
    coupling
    {
        type        noSlip;         // noSlip | frictional | ibm
        nSubSteps   20;             // DPD sub-steps per fluid step
        thermalNoise true;          // noSlip, frictional
    }
    wall                            // optional
    {
        range       2e-6;           // [m]
        strength    1e-9;           // [N]
        lubrication { actsOn fluid; }   // optional: the sub-grid film
    }
    \endverbatim
    \table
        Property  | Description                             | Required | Default
        centre    | initial centroid of the shell vertices [m] | yes |
        velocity  | initial velocity added to all particles [m/s] | no | (0 0 0)
        kernel    | delta kernel (immersedBoundaryStencil)  | yes |
        coupling  | sub-dictionary: spheroidCoupling         | no  | noSlip
        coupling/nSubSteps | DPD sub-steps per fluid step    | no  | ceil(deltaT/dt_stable)
        wall      | sub-dictionary: spheroidWallContact     | no  | no contact
        shareDpdWork | in parallel: each processor computes the core pairs and wall contact of its share of the particles (dpd::WorkShare), bitwise the same as all on each | no | true
    \endtable
    constant/transportProperties: \c rho [kg/m3] is required; an interior
    viscosity is its transportModel spheroidMixture (the old entry
    viscosityRatio here is refused, naming that place).
    controlDict: deltaT is the fluid step, constant during the run.

SourceFiles
    immersedSpheroid.C          (controls, model, construction)
    immersedSpheroidCoupling.C  (stencil, fluid response, coupling set-up)
    immersedSpheroidNew.C       (selector)
    immersedSpheroidCorrect.C   (the fluid step, momentum, report)
    immersedSpheroidIO.C        (write times, restart file, cloud)


\*---------------------------------------------------------------------------*/

#ifndef immersedSpheroid_H
#define immersedSpheroid_H

#include "spheroidHost.H"
#include "immersedBoundaryStencil.H"
#include "immersedFluidResponse.H"
#include "spheroidCoupling.H"
#include "spheroidWallContact.H"
#include "immersedSpheroidFiles.H"
#include "membraneFluxMeter.H"
#include "couplingPhaseTimes.H"

#include "fvMesh.H"
#include "volFields.H"
#include "DynamicList.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class passiveParticleCloud;

/*---------------------------------------------------------------------------*\
                       Class immersedSpheroid Declaration
\*---------------------------------------------------------------------------*/

class immersedSpheroid
{
    // Private Data

        //- The case
        Time& runTime_;
        const fvMesh& mesh_;

        //- constant/spheroidProperties
        spheroidProperties props_;

        //- Fluid density [kg/m3] and time step [s]
        scalar rho_, deltaT_;

        //- Kinematic viscosity [m2/s] (Newtonian; 0 otherwise)
        scalar nu_;

        //- DPD sub-steps per fluid step
        label nSub_;

        //- Model parameters, time step deltaT/nSub
        dpd::ModelParameters params_;

        //- The model with its load, writers and restart (spheroidHost),
        //  on the reference shell placed at the centre
        std::unique_ptr<spheroidHost> host_;

        //- Stencil, the fluid's response at it, coupling, walls
        autoPtr<immersedBoundaryStencil> stencil_;
        autoPtr<immersedFluidResponse> fluid_;
        autoPtr<spheroidCoupling> coupling_;
        autoPtr<spheroidWallContact> wall_;

        //- Per-step data files, the membrane's flux between rows of
        //  spheroid.dat, the phases' CPU time
        std::unique_ptr<immersedSpheroidFiles> files_;
        std::unique_ptr<membraneFluxMeter> fluxMeter_;
        couplingPhaseTimes times_;

        //- Per shell vertex (model units): fluid velocity, coupling force
        //  of the last evaluation, impulse from the fluid over the step
        dpd::Points u_, Fc_, J_;

        //- In the sub-steps (the coupling acts)
        bool active_;

        //- Per shell vertex: fluid velocity [m/s], force given to the fluid
        //  [N], at the last step
        vectorField uSI_, FfluidSI_;

        //- The coupling force at the start of the step (for a failure;
        //  the host keeps the particles')
        dpd::Points lastFc_;

        //- Force of the walls and the load on the shell at the last
        //  evaluation [model], and at the start of the step; its impulse
        //  over the step
        dpd::Vec3 Fext_, lastFext_, Jext_;

        //- The coupling force before the current sub-step
        dpd::Points FcOld_;

        //- Contact force of the other bodies of a set on the shell
        //  vertices [model] (setContactForce; empty: none)
        dpd::Points contact_;

        //- A body of a set (immersedSpheroidSet): its owner marks the
        //  written times complete, once every body wrote
        bool inSet_;

        //- The set's common number of sub-steps (<= 0: this body's own)
        label nSubFixed_;


    // Private Member Functions

        //- Read rho, the DPD step; the parameters
        void readControls();

        //- Build everything from props_ (both constructors)
        void construct();

        //- " of body <name>" for a body of a set, else empty
        std::string bodyWords() const;

        //- Build the model: fresh or from the state at the start time
        void createModel();

        //- Build the stencil and the fluid's response; the coupling
        void createCoupling(const pointField& X);

        //- Read the coupling's restart file, or write the start time
        void startCoupling();

        //- The model's external force: the load, the walls, the coupling
        void attachCouplingForce();

        //- Stop on a failed fluid step, after writing the start of the step
        //  (fluid and spheroid)
        void failStep(const dpd::InstabilityError& err);

        //- The fluid's flux through the membrane since the last row
        //  [m^3/s]: the fluid passing through it and the net rate dV/dt
        //  (collective; starts the next row's interval)
        scalarList membraneFluxes();

        //- Write the coupling file
        void writeCoupling(const dpd::Points& Fc) const;

        //- Write the lagrangian cloud of this spheroid alone
        void writeCloud() const;


public:

    //- Runtime type information
    ClassName("immersedSpheroid");


    // Constructors

        //- Construct for the case; reads constant/spheroidProperties
        immersedSpheroid(Time& runTime, const fvMesh& mesh);

        //- A named body of a set (immersedSpheroidSet): its dictionary,
        //  and the set's common number of DPD sub-steps per fluid step
        immersedSpheroid
        (
            Time& runTime,
            const fvMesh& mesh,
            const dictionary& bodyDict,
            const word& body,
            const label nSubSteps
        );

        //- No copy construct
        immersedSpheroid(const immersedSpheroid&) = delete;

        //- No copy assignment
        void operator=(const immersedSpheroid&) = delete;


    // Selectors

        //- The spheroid of the case, or nullptr if there is no
        //  constant/spheroidProperties
        static autoPtr<immersedSpheroid> New(Time& runTime, const fvMesh& mesh);

        //- Does the case have a constant/spheroidProperties? FatalError if
        //  it is not a dictionary
        static bool found(const Time& runTime);

        //- Before the fluid fields are read: refuse a start time that a
        //  kill cut short, naming the last complete one (a case with
        //  constant/spheroidProperties; spheroidState::continues)
        static void checkStartTime(const Time& runTime);

        //- The DPD sub-steps per fluid step deltaT of the spheroid of
        //  props: coupling/nSubSteps, or the fewest that keep the DPD step
        //  stable; FatalIOError on an entry below that
        static label subSteps(const spheroidProperties& props, const scalar deltaT);

        //- The top-level entries of a spheroid's dictionary read here
        static const wordList& entries();


    //- Destructor
    ~immersedSpheroid();


    // Member Functions

        //- The model
        const dpd::SpheroidModel& model() const
        {
            return host_->model();
        }

        //- The body's name (empty: the one spheroid of the case)
        const word& name() const
        {
            return props_.body();
        }

        //- DPD sub-steps per fluid step
        label nSubSteps() const
        {
            return nSub_;
        }

        //- The fluid's density [kg/m3]
        scalar fluidDensity() const
        {
            return rho_;
        }

        //- Shell vertex positions [m]
        tmp<pointField> shellPoints() const;

        //- The shell's triangles
        const std::vector<dpd::Triangle>& shellTriangles() const
        {
            return host_->model().triangles();
        }

        //- Advance the spheroid over the fluid step and add its force to
        //  the kinematic body force fB [m/s2]; U is u^n. The same as
        //  beginStep(U), nSubSteps() x subStep(), endSubSteps(),
        //  spreadForce(fB), with a failure written and stopped (failStep)
        void correct(const volVectorField& U, volVectorField& fB);

        //- The fluid step's start: u^n at the vertices, the state kept
        void beginStep(const volVectorField& U);

        //- One DPD sub-step (throws dpd::InstabilityError)
        void subStep();

        //- After the sub-steps: the coupling's end of step
        void endSubSteps();

        //- The impulse the particles received, back to the fluid
        void spreadForce(volVectorField& fB);

        //- Back to the state kept by beginStep (a failed step)
        void restoreStep();

        //- The shell vertex positions [m] into x (3 x numShell)
        void shellPositionsSI(dpd::Points& x) const;

        //- The contact force of the other bodies on the shell vertices
        //  [N] (3 x numShell), held over the next sub-step
        void setContactForce(const dpd::Points& F);

        //- Write state, coupling, outputs at the current time (collective)
        void writeAll();

        //- Add this processor's shell vertices to the cloud, with their
        //  velocity [m/s], the force on the fluid [N] and their index
        void addToCloud
        (
            passiveParticleCloud& cloud,
            DynamicList<vector>& U,
            DynamicList<vector>& f,
            DynamicList<label>& vertex
        ) const;

        //- Write the fields of a cloud "spheroid" (body: each particle's
        //  body index, or nullptr for the one spheroid)
        static void writeCloudFields
        (
            const fvMesh& mesh,
            const UList<vector>& U,
            const UList<vector>& f,
            const UList<label>& vertex,
            const UList<label>* body
        );

        //- Does the fluid take part of the drag implicitly (the
        //  coupling's implicitFluidDrag)?
        bool implicitDrag() const;

        //- After correct(): the fluid's implicit drag coefficient beta =
        //  sum_i zeta_f delta_h(x - X^n_i)/rho [1/s] (zeta_f the coupling's
        //  implicitFluidDrag), for the momentum term beta (U - U^n)
        void dragCoefficient(volScalarField& beta) const;

        //- Whether the wall film's friction acts on the fluid
        //  (wall { lubrication { actsOn fluid; } })
        bool wallFilmOnFluid() const;

        //- After correct(): its coefficient beta_w = sum_i gamma_i
        //  delta_h(x - X^n_i)/rho [1/s] (gamma_i of the vertices at
        //  X^{n+1}, spread with the stencil of X^n, as the drag), for the
        //  momentum sink beta_w U
        //  (with resolvedPart measured: beta_w of the whole film and the
        //  source of the mesh's part, sum_i mu a_i u_P,t/d_P delta_h/rho)
        void wallFilmCoefficient
        (
            const volVectorField& U,
            volScalarField& beta,
            volVectorField& source
        ) const;

        //- Indicator of the interior: 1 inside, 0 outside, smoothed over
        //  the kernel width (cells in the shell's bounding box only)
        void indicator(volScalarField& I) const;

        //- Momentum of the particles [kg m/s] (without the shell for a
        //  coupling with massless markers, ibm)
        vector momentum() const;

        //- Print the momentum of fluid + particles (U at the end of the
        //  step) and the wall contacts
        void report(const volVectorField& U) const;

        //- At a write time: state, coupling, VTK, spheroid.dat (with the
        //  fluid's flux through the membrane), cloud; collective
        void write();

        //- Print the CPU time per fluid step of the coupling phases, with
        //  that of the pressure-velocity solution cpuPU [s, total]
        void summary(const scalar cpuPU) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
