// Physical inputs of the spheroid model (paper sec. 2.4-2.7, Table 1) and
// their translation into the model units of the DPD core (paper eqs. 15-18,
// see unitScaling.h), following Fedosov, Caswell & Karniadakis 2010
// (Biophys. J. 98:2215) for the WLC-POW shell.
//
// SpheroidParameters: plain struct of PHYSICAL inputs (SI), plus the few
// choices that only exist in model units. Defaults = the paper's Table 1
// (paperTable1() in parameterPresets.h returns exactly these).
//
// \table
//   entry                    | unit     | default          | meaning
//   diameter                 | m        | 286e-6           | D0, shell diameter (sec. 2.1)
//   numVertices              | -        | 1940             | Nv (>= 12); Nt = 2Nv - 4, Ns = 3Nt/2
//   targetArea               | m^2      | pi D0^2          | A0tot (eq. 13); unset = sphere
//   targetVolume             | m^3      | pi D0^3 / 6      | V0tot (eq. 14); unset = sphere
//   prestress                | -        | 0                | alpha in [0, 1): the stress-free shape
//                            |          |                  | is the shell scaled by 1/(1 + alpha)
//                            |          |                  | (prestress.h); l0 is its rest length
//   temperature              | K        | 296.15           | T = 23 + 273.15 (Table 1)
//   shearModulus             | N/m      | 6.3e-6           | mu0, linear shear modulus (Table 1 u_0)
//   youngModulus             | N/m      | unset            | Y, alternative input: give exactly one
//                            |          |                  | of shearModulus / youngModulus
//   x0                       | -        | 1/2.2            | l0 / lmax, in (0, 1)
//   m                        | -        | 2                | POW exponent (> 0)
//   bendingRigidity          | J        | 3.6e-15          | kc (>= 0); kb = 2 kc / sqrt(3)
//   ka                       | N/m      | 6.17e-5          | global area modulus (eq. 13)
//   kd                       | N/m      | 1.26e-5          | local area modulus (eq. 13)
//   kv                       | Pa       | 836.18           | volume (bulk) modulus (eq. 14), >= 0
//                            |          |                  | (0: no volume constraint)
//   membraneViscosity        | Pa s     | 5.1e-2           | eta_m (Table 1), Fedosov's convention
//   gammaCOverGammaT         | -        | 1/3              | gammaC / gammaT (>= 1/3: gT <= 3 gC)
//   outerViscosity           | Pa s     | 1.2e-3           | eta_o, recorded for the fluid coupling
//   innerViscosity           | Pa s     | 6.0e-3           | eta_i = 5 eta_o, idem (not used here)
//   d0Model                  | model    | 286.07           | D0^M (Table 1), sets L = D0/D0^M
//   youngModel               | model    | 400              | Y^M (Table 1 Y_0^M)
//   membraneViscosityModel   | model    | 20.4             | eta_m^M = 400 x 0.051 (Table 1 "400 eta_m")
//   particleMass             | model    | 1                | mass of a core particle
//   shellSurfaceDensity      | model    | 0.0075458        | rho_s, shell mass per area; each
//                            |          | 1940/(pi 286.07^2) vertex: rho_s A0tot / Nv (see below)
//   hasCore                  | -        | true             | fill the shell with core particles
//   coreNumberDensity        | 1/m^3    | 2 / (16e-6)^3    | n, so that n rc^3 = 2
//   coreCutoff               | m        | 16e-6            | rc of the core pair forces (eq. 2)
//   coreRepulsion            | model    | 20               | a_ij (force, eq. 2; Table sec. 2.3.1)
//   coreGamma                | model    | 20               | DPD friction gamma of the core
//   penaltyStrength          | model    | unset: 4mu0/sqrt3| core-membrane penalty stiffness
//                            |          |                  | (force per penetration depth, sec. 2.3.4)
//   timeStep                 | model    | unset: auto      | dt; unset = stableTimeStep, rounded down
//   timeStepSafety           | -        | 0.2              | dt_stable = safety x explicit limit
// \endtable
//
// Interpretations (the paper gives no units for these; document and let the
// user override):
// - ka = 6.17e-5 and kd = 1.26e-5 are surface moduli in N/m (about 10 mu0 and
//   2 mu0); kv = 836.18 is a bulk modulus in Pa = J/m^3, as the energies of
//   eqs. 13-14 require (ka (A - A0)^2 / (2 A0) is an energy if ka is N/m).
// - Table 1's "Y = 3.92453 u_p" is Fedosov's ratio Y/mu0 for ka = 49 mu0,
//   kd = mu0; with the table's own ka, kd the formulas give Y = 3.73 mu0. We
//   use the formulas: K = 2 mu0 + ka + kd, Y = 4 K mu0 / (K + mu0).
// - eta_m^M: Table 1 lists "eta_m^M = 400 eta_m", read as the number
//   400 x 0.051 = 20.4. It satisfies what a default must: the shell's
//   viscous relaxation time eta_m^M D0^M / Y^M = 14.6 model times is ~9000
//   steps of the automatic dt, and the inertial time m/gammaT = 0.092 is
//   160 times shorter (inertia negligible), while the membrane friction is
//   not the term that limits dt (see stableTimeStep).
// - Core (the paper gives a_ij = 20, rc = 1 in its own DPD units only): rc =
//   16 um = 1.3 x the mean edge length L_eff = 12.4 um of the 1940-vertex
//   286 um shell, so a core particle always overlaps several membrane
//   vertices and cannot slip between them; n rc^3 = 2 gives ~8.4 neighbours
//   per particle and N = n pi D0^3 / 6 = 5981 core particles. a = 20 model
//   force units (1.2 pN): a soft filler whose static pressure (~0.03 model,
//   ~2 mPa) leaves the load to the volume constraint kv; gamma = 20 gives a
//   core velocity relaxation time ~0.09 model times (<< 14.6) and a core
//   dissipation ~1/7 of the membrane's, so the calibrated eta_m governs the
//   dynamics as in the paper.
//
// - Shell mass (model units: it is artificial, the real shell's inertia is
//   negligible at Re << 1): a SURFACE DENSITY rho_s, not a mass per vertex,
//   so that the shell's mass, and with it its inertial response to a load,
//   does not depend on Nv. A fixed mass per vertex (the former
//   particleMass for every particle) makes the total mass grow as Nv: on
//   the 80 um shell under the compression schedule of src/modelGap the
//   shell then rings with a period growing as sqrt(Nv) and its camera
//   strain differs more between successive resolutions as Nv grows; with
//   one rho_s the differences shrink (tutorials/modelGap/doc/notes.md, "Is
//   the shell resolution-converged?"). The default is the paper's shell at its
//   resolution: one model mass per vertex of the 1940-vertex, D0^M =
//   286.07 shell. The core particles keep particleMass (the core is a DPD
//   fluid of a given number density, independent of Nv).
//
// deriveModelParameters() turns the inputs into everything the force terms
// need, in model units; the mean edge length l0 is either L_eff =
// sqrt(4 A0 / sqrt3) with A0 = A0tot / Nt (the paper's Table 1, Fedosov's
// choice) or taken from the actual mesh (ReferenceShape overload). Use the
// latter for a run: the inscribed polyhedron's area and volume lie slightly
// below pi D0^2 and pi D0^3 / 6, and targets that differ from the mesh's own
// pre-stress the shell through the area and volume constraints.
// A prestress alpha > 0 (prestress.h) divides that l0 by 1 + alpha: mu0 is
// the modulus of the stress-free network (its persistence length p follows).
#ifndef DPDCORE_SPHEROIDPARAMETERS_H
#define DPDCORE_SPHEROIDPARAMETERS_H

#include <optional>

#include "triMesh.h"
#include "unitScaling.h"

namespace dpd {

// Default core cut-off and density (see above).
constexpr double kDefaultCoreCutoff = 16e-6;  // m
constexpr double kDefaultCoreNumberDensity =
    2.0 / (kDefaultCoreCutoff * kDefaultCoreCutoff * kDefaultCoreCutoff);  // 1/m^3

// Default shell surface density (model mass per model area): one model mass
// per vertex of the paper's shell (1940 vertices on a sphere of D0^M = 286.07).
constexpr double kDefaultShellSurfaceDensity =
    1940.0 / (3.14159265358979323846 * 286.07 * 286.07);

struct SpheroidParameters {
  // Shell geometry and temperature
  double diameter = 286e-6;             // D0 [m]
  int numVertices = 1940;               // Nv
  std::optional<double> targetArea;     // A0tot [m^2], unset = pi D0^2
  std::optional<double> targetVolume;   // V0tot [m^3], unset = pi D0^3 / 6
  double prestress = 0.0;               // alpha [-], stress-free shape = shell / (1 + alpha)
  double temperature = 23.0 + 273.15;   // T [K]

  // Shell elasticity (exactly one of shearModulus, youngModulus)
  std::optional<double> shearModulus = 6.3e-6;  // mu0 [N/m]
  std::optional<double> youngModulus;           // Y [N/m]
  double x0 = 1.0 / 2.2;                // l0 / lmax
  double m = 2.0;                       // POW exponent
  double bendingRigidity = 3.6e-15;     // kc [J]
  double ka = 6.17e-5;                  // [N/m]
  double kd = 1.26e-5;                  // [N/m]
  double kv = 836.18;                   // [Pa]

  // Viscosities
  double membraneViscosity = 5.1e-2;    // eta_m [Pa s]
  double gammaCOverGammaT = 1.0 / 3.0;  // gammaC / gammaT
  double outerViscosity = 1.2e-3;       // eta_o [Pa s] (fluid coupling)
  double innerViscosity = 5.0 * 1.2e-3; // eta_i [Pa s] (fluid coupling)

  // Model-unit choices
  double d0Model = 286.07;                     // D0^M
  double youngModel = 400.0;                   // Y^M
  double membraneViscosityModel = 400.0 * 5.1e-2;  // eta_m^M
  double particleMass = 1.0;                   // core particle mass (model)
  double shellSurfaceDensity = kDefaultShellSurfaceDensity;  // rho_s (model mass / model area)

  // Core (free DPD particles inside the shell)
  bool hasCore = true;
  double coreNumberDensity = kDefaultCoreNumberDensity;  // n [1/m^3]
  double coreCutoff = kDefaultCoreCutoff;                // rc [m]
  double coreRepulsion = 20.0;                           // a_ij (model force)
  double coreGamma = 20.0;                               // gamma (model)
  std::optional<double> penaltyStrength;                 // model force / model length

  // Time integration
  std::optional<double> timeStep;   // dt (model)
  double timeStepSafety = 0.2;      // in (0, 1]
};

// Everything in model units (unitScaling.h), ready for the force terms.
struct ModelParameters {
  UnitScaling units;              // model <-> SI
  SpheroidParameters physical;    // the (validated) inputs

  double kBT = 0;                 // (kBT)^M = kB T / E

  // Shell geometry
  int numVertices = 0, numTriangles = 0, numEdges = 0;  // Nv, Nt = 2Nv-4, Ns = 3Nt/2
  double diameter = 0;            // D0^M
  double areaTotal = 0;           // A0tot of the given shell
  double volumeTotal = 0;         // V0tot of the given shell (eq. 14's target)
  double area0 = 0;               // A0 = A0tot / Nt
  // Prestress alpha (prestress.h): the elastic reference is the given shell
  // scaled by 1/(1 + alpha), so the area targets of eq. 13 are A0tot and A0
  // over (1 + alpha)^2 and the springs' rest length is l0 below.
  double prestress = 0;
  double l0 = 0;                  // mean rest length of the springs (stress-free shape)
  bool l0FromMesh = false;        // false: l0 = L_eff = sqrt(4 A0 / sqrt3)

  // WLC-POW springs (wlcPowSpring.h)
  double x0 = 0, m = 0;
  double lmax = 0;                // l0 / x0
  double p = 0;                   // persistence length from the target mu0
  double kp = 0;                  // POW coefficient, force-free at l0
  double shearModulus = 0;        // target mu0^M
  double youngModulus = 0;        // Y^M = 4 K mu0 / (K + mu0)
  double areaCompressionModulus = 0;  // K^M = 2 mu0 + ka + kd

  // Bending (bendingForce.h)
  double kc = 0, kb = 0;          // kb = 2 kc / sqrt3
  double theta0 = 0;              // Fedosov's theta0(Nv) [rad]

  // Area and volume constraints (eqs. 13-14)
  double ka = 0, kd = 0, kv = 0;

  // Membrane viscosity (eqs. 3-4): eta_m^M = sqrt3 gT + sqrt3 gC / 4
  double membraneViscosity = 0;
  double gammaT = 0, gammaC = 0;
  double mass = 0;                // core particle mass (particleMass)
  double shellSurfaceDensity = 0; // rho_s
  double vertexMass = 0;          // shell vertex mass rho_s A0tot / Nv

  // Core
  bool hasCore = false;
  int numCoreParticles = 0;       // round(n V0tot)
  double coreNumberDensity = 0, coreCutoff = 0, coreRepulsion = 0, coreGamma = 0;
  double penaltyStrength = 0;

  // Time integration
  double timeStep = 0;
  double timeStepSafety = 0;
};

// Throws InputError naming the parameter and the allowed range, for every
// unphysical input (see the test paramsValidationTest.cpp for the list).
void validate(const SpheroidParameters& in);

// Everything in model units. l0 = L_eff = sqrt(4 A0 / sqrt3), A0 = A0tot/Nt.
// Validates the input; a given timeStep is checked with validateTimeStep.
ModelParameters deriveModelParameters(const SpheroidParameters& in);

// The actual reference mesh, in MODEL units (built with D0^M, e.g.
// makeSphere(Nv, D0^M / 2)): mean edge length, total area, enclosed volume.
struct ReferenceShape {
  int numVertices = 0;
  double meanEdgeLength = 0;
  double area = 0;
  double volume = 0;
};
ReferenceShape referenceShape(const TriMesh& meshInModelUnits);

// As above, but l0, A0tot, V0tot (and A0 = A0tot/Nt) from the mesh. Its
// vertex count must equal in.numVertices (InputError otherwise).
ModelParameters deriveModelParameters(const SpheroidParameters& in, const ReferenceShape& mesh);

// Fedosov's l0 for a mesh of total area A with Nt triangles:
// L_eff = sqrt(4 A0 / sqrt3), A0 = A / Nt (side of the equilateral triangle of area A0).
double effectiveEdgeLength(double totalArea, int numTriangles);

}  // namespace dpd

#endif
