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
    The DPD spheroid immersed in the fluid of spheroidFoam: it owns the
    dpd::SpheroidModel (built from constant/spheroidProperties, as
    dpdSpheroidFoam's), the immersed-boundary stencil of its shell vertices,
    the run-time selected coupling (spheroidCoupling: noSlip, frictional
    or ibm),
    the optional wall contact (spheroidWallContact), and its outputs. The
    solver uses it through a few calls:

    \verbatim
    autoPtr<immersedSpheroid> spheroid(immersedSpheroid::New(runTime, mesh));
    ...
    ++runTime;
    fB = uniform;
    if (spheroid) spheroid->correct(U, fB);   // before the PIMPLE loop
    ... PIMPLE loop ...
    if (spheroid) spheroid->report(U);        // momentum balance line
    runTime.write();
    if (spheroid) spheroid->write();          // state, VTK, dat, cloud
    \endverbatim

    correct(U, fB), once per fluid step deltaT:
    -# the stencil of the shell vertices X_i(t^n) is updated and u^n is
       interpolated to them (u held over the step: explicit coupling),
       with the fluid's stiffness K_i at each vertex if the coupling uses
       it (noSlip);
    -# the model advances n_sub = ceil(deltaT/dt_stable) DPD sub-steps of
       dt = deltaT/n_sub (or nSubSteps), the coupling force Fc_i acting on
       the shell vertices in each force evaluation (with the walls');
    -# the impulse the particles received from the fluid,
       J_i = sum_k dt/2 (Fc_i^k + Fc_i^{k+1}) (the velocity-Verlet weights,
       plus the velocity reset of ibm), is given back: fB += spread(-J_i/
       deltaT)/rho, so that momentum of fluid + particles is conserved
       exactly by the transfer (and by the fluid solver to its tolerance).

    Units: SI outside (fB kinematic [m/s2], rho from transportProperties),
    model units inside via the model's dpd::UnitScaling.

    Restart: \<time\>/spheroid/ holds the model state (spheroidState) and
    the file \c coupling (the coupling force of the last evaluation and the
    coupling's own state, e.g. noSlip's traction): a run started from a written time
    continues the spheroid exactly; the fluid continues from its written
    fields (exact with writeFormat binary).

    Failures: a DPD instability (NaN, a spring past lmax) stops the run
    after writing the state of the start of the failed fluid step (fluid
    and spheroid) as a time directory; a leaked core at a write time stops
    it without writing.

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
    \endtable
    constant/transportProperties: \c rho [kg/m3] is required; an interior
    viscosity is its transportModel spheroidMixture (the old entry
    viscosityRatio here is refused, naming that place).
    controlDict: deltaT is the fluid step, constant during the run.

SourceFiles
    immersedSpheroid.C          (construction)
    immersedSpheroidCorrect.C   (the fluid step, momentum, timings)
    immersedSpheroidIO.C        (outputs, restart files, indicator)
    immersedSpheroidFluidResponse.C (the fluid's response at the vertices)
    

\*---------------------------------------------------------------------------*/

#ifndef immersedSpheroid_H
#define immersedSpheroid_H

#include "spheroidProperties.H"
#include "spheroidLoad.H"
#include "spheroidState.H"
#include "spheroidVtkWriter.H"
#include "spheroidDataWriter.H"
#include "immersedBoundaryStencil.H"
#include "spheroidCoupling.H"
#include "spheroidWallContact.H"

#include "fvMesh.H"
#include "volFields.H"
#include "OFstream.H"

#include <memory>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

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

        //- The reference shell, placed at the centre (model units)
        dpd::TriMesh reference_;

        //- Load, model
        autoPtr<spheroidLoad> load_;
        std::unique_ptr<dpd::SpheroidModel> model_;

        //- Stencil, coupling, walls
        autoPtr<immersedBoundaryStencil> stencil_;
        autoPtr<spheroidCoupling> coupling_;
        autoPtr<spheroidWallContact> wall_;

        //- Outputs (master only)
        std::unique_ptr<spheroidVtkWriter> vtk_;
        std::unique_ptr<spheroidDataWriter> data_;
        std::unique_ptr<OFstream> momentumDat_;

        //- Per fluid step (report): the momentum of fluid and particles;
        //  with walls, the nearest wall distance and the film's force
        std::unique_ptr<OFstream> balanceDat_, wallDat_;

        //- Per shell vertex (model units): fluid velocity, coupling force
        //  of the last evaluation, impulse from the fluid over the step
        dpd::Points u_, Fc_, J_;

        //- 1/a_c per cell [s] (inverseMomentumDiagonal)
        scalarField invA_;

        //- In the sub-steps (the coupling acts)
        bool active_;

        //- Per shell vertex: fluid velocity [m/s], force given to the fluid
        //  [N], at the last step
        vectorField uSI_, FfluidSI_;

        //- The state at the start of the step (for a failure)
        dpd::Points lastX_, lastV_, lastF_, lastFc_;
        std::uint64_t lastStep_;

        //- Force of the walls and the load on the shell at the last
        //  evaluation [model], and at the start of the step
        dpd::Vec3 Fext_, lastFext_;

        //- Since the last row of spheroid.dat (membraneFluxes): the shell
        //  vertices [model] and the time [s] then, the sum of u^n at the
        //  vertices over the steps [m/s], its first term and the count
        dpd::Points rowX_;
        scalar rowTime_;
        vectorField rowUSum_, rowU0_;
        label rowSteps_;

        //- CPU time [s]: interpolation (+ stencil), DPD sub-steps, spreading
        scalar cpuInterp_, cpuDpd_, cpuSpread_;

        //- Steady-clock time [s] of the wall contact in the DPD sub-steps
        //  (a part of the model's external phase, dpd::StepTimes)
        scalar wallClock_;
        label nSteps_;


    // Private Member Functions

        //- Read rho, the DPD step; the parameters
        void readControls();

        //- Build the model: fresh or from the state at the start time
        void createModel();

        //- Shell vertex positions [m]
        tmp<pointField> shellPoints() const;

        //- postProcessing/spheroid/<start time>/name (the master writes)
        fileName outputFile(const word& name) const;

        //- postProcessing/spheroid/<start>/setup.dat: the fluid-side
        //  stiffness Kf and M_f/deltaT [kg/s], the wall film's set-up
        void writeSetup(const scalar Kf, const scalar MfByDeltaT) const;

        //- Response at each vertex when all vertices push with a unit
        //  force and each cell answers a force density with perCell (b),
        //  or with 1 (b1)
        void collectiveResponse
        (
            const scalarField& perCell,
            scalarField& b1,
            scalarField& b
        ) const;

        //- The fluid mass a vertex drags, smallest over the vertices [kg]
        scalar fluidMass() const;

        //- 1/a_c, a_c the momentum matrix's diagonal per volume [s]
        tmp<scalarField> inverseMomentumDiagonal() const;

        //- At each vertex: the force per unit velocity change over one
        //  fluid step K_i [kg/s] (inertia and viscosity) and the fluid mass
        //  dragged M_i [kg] (inertia alone), all vertices pushing together
        void vertexFluidResponse(scalarField& K, scalarField& M) const;

        //- The smallest K_i [kg/s]
        scalar fluidDrag() const;

        //- The state now
        spheroidState currentState() const;

        //- The descriptions of the flux columns of spheroid.dat
        static List<string> fluxColumns();

        //- The fluid's flux through the membrane since the last row
        //  [m^3/s]: the fluid passing through it and the net rate dV/dt
        //  (collective; starts the next row's interval)
        scalarList membraneFluxes();

        //- Write state, coupling, outputs at the current time
        void writeAll();

        //- Write the coupling file
        void writeCoupling(const dpd::Points& Fc) const;

        //- Write the lagrangian cloud
        void writeCloud() const;


public:

    //- Runtime type information
    ClassName("immersedSpheroid");


    // Constructors

        //- Construct for the case; reads constant/spheroidProperties
        immersedSpheroid(Time& runTime, const fvMesh& mesh);

        //- No copy construct
        immersedSpheroid(const immersedSpheroid&) = delete;

        //- No copy assignment
        void operator=(const immersedSpheroid&) = delete;


    // Selectors

        //- The spheroid of the case, or nullptr if there is no
        //  constant/spheroidProperties
        static autoPtr<immersedSpheroid> New(Time& runTime, const fvMesh& mesh);

        //- Before the fluid fields are read: refuse a start time that a
        //  kill cut short, naming the last complete one (a case with
        //  constant/spheroidProperties; spheroidState::continues)
        static void checkStartTime(const Time& runTime);


    //- Destructor
    ~immersedSpheroid();


    // Static Member Functions

        //- CPU time of this process [s], ns resolution (cpuTime ticks at
        //  10 ms, too coarse for the phases of one step)
        static scalar cpuSeconds();


    // Member Functions

        //- The model
        const dpd::SpheroidModel& model() const
        {
            return *model_;
        }

        //- Advance the spheroid over the fluid step and add its force to
        //  the kinematic body force fB [m/s2]; U is u^n
        void correct(const volVectorField& U, volVectorField& fB);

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
