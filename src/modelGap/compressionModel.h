// The compression experiment as a function: physical parameters and the
// candidate effects in, time series of the camera observables out. It runs
// the DPD spheroid of src/dpdCore in process (no OpenFOAM, no files), so
// that an optimiser can call it hundreds of times, and several calls can
// run at once on separate threads (dpd::SpheroidModel keeps all its state
// in the object and draws counter-based random numbers: no globals).
//
// Load: the paper's compression (sec. 2.7, dpd::compressionLoad: force F on
// each of +X, -X, +Y, -Y, on following patches of the fraction
// contactFraction of the vertices) scaled by a SCHEDULE s(t): 0 before
// loadStart, a linear ramp to 1 at loadEnd, held, a linear ramp down to 0
// from releaseStart to releaseEnd, 0 until endTime. The paper's load is
// constant (s = 1 from t = 0); the schedule gives the experiment phases -
// approach, loading, hold, release, recovery - so that timing and
// residual-strain signatures exist. It is a load of this file (an
// external-force callback of dpd::SpheroidModel), not a spheroidLoad.
//
// Effects (all off by default; each one is the physical term a catalogue
// entry frees, see effects.h):
//   shearModulusFactor, membraneViscosityFactor, bendingFactor, kvFactor,
//   coreGammaFactor: multiply mu0, eta_m, kc, kv, the core's DPD gamma;
//   surfaceTension T0 [N/m]: a uniform prestress of the shell, energy
//     U = T0 A (A the shell's area), f_i = -T0 dA/dx_i with, per triangle
//     (a, b, c) of unit normal n, dA/da = (b - c) x n / 2; balanced by the
//     core's volume constraint (the shell shrinks until kv dV/V = 2 T0/R);
//   wallFriction zeta [Pa s/m]: viscous friction of the walls on the
//     vertices of the loaded patches, f_i = -zeta A_v s(t) v_t,i, v_t the
//     velocity tangential to the wall, A_v = A0tot/Nv the area per vertex;
//   adhesion sigma_a [Pa]: the vertices in contact at releaseStart stick to
//     their wall: while the wall retracts along its normal they are held in
//     the wall's plane by a tether to their position at releaseStart,
//     f_i = -k (x_t - x_t0), k = sigma_a A_v / delta, delta = 0.02 D0, which
//     breaks for good once its force exceeds sigma_a A_v.
//
// Output, sampled every sampleInterval: time [s], strain (mean camera
// strain, outlineStrain.h, reference = the first frame), segmentStrain<k>,
// projectedArea [m^2], lengthX, lengthZ [m], volume [m^3].
#ifndef MODELGAP_COMPRESSIONMODEL_H
#define MODELGAP_COMPRESSIONMODEL_H

#include <functional>
#include <string>
#include <vector>

#include "silhouette.h"
#include "spheroidModel.h"
#include "spheroidParameters.h"

namespace modelGap {

struct LoadSchedule {
  double loadStart = 0.02, loadEnd = 0.05;        // [s]
  double releaseStart = 0.12, releaseEnd = 0.14;  // [s]
  double endTime = 0.22;                          // [s]
  double factor(double t) const;                  // s(t) in [0, 1]
  void validate() const;                          // std::invalid_argument
};

struct ModelVariant {
  double shearModulusFactor = 1, membraneViscosityFactor = 1, bendingFactor = 1;
  double kvFactor = 1, coreGammaFactor = 1;
  double surfaceTension = 0;   // T0 [N/m]
  double wallFriction = 0;     // zeta [Pa s/m]
  double adhesion = 0;         // sigma_a [Pa]
  // [rad] NOT a catalogue effect (the generator's test of "unexplained",
  // decision.h): the X contacts sit this angle above the equator, towards
  // +Z (misaligned plates); the push stays along X
  double contactTilt = 0;
};

struct CompressionSetup {
  dpd::SpheroidParameters physical;     // SI inputs (numVertices is the shell's)
  dpd::SpheroidModelOptions options;    // seed, law, ...
  dpd::Camera camera;                   // default: along Y, u = Z, v = X
  int numPoints = 10;                   // outline points
  double force = 560e-12;               // F [N] per side at s = 1
  double contactFraction = 0.05;
  LoadSchedule schedule;
  double sampleInterval = 0.002;        // [s]
  // DPD time step [s]; <= 0: the stable step of the variant's parameters.
  // A fit sets it once (the smallest stable step over the bounds) so that
  // every evaluation integrates with the same step.
  double timeStep = -1;
  // Called at every sample with its time [s] and the shell in metres (the
  // shapes a camera would film, synthetic.h); empty: none
  std::function<void(double, const dpd::TriMesh&)> onSample;
};

// Time series of named observables on a common time base.
struct Series {
  std::vector<double> time;
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // values[c][i]
  int find(const std::string& name) const;
};

// Parameters of a setup with a variant applied (model units, the shell's
// own reference shape), with the time step of the setup or the stable one.
dpd::ModelParameters variantParameters(const CompressionSetup& s, const ModelVariant& v,
                                       const dpd::TriMesh& shell, bool autoTimeStep);
// The stable time step [s] of the variant.
double stableTimeStep(const CompressionSetup& s, const ModelVariant& v);

// The names of the output columns of simulateCompression.
std::vector<std::string> compressionColumns(int numPoints);

// Runs the experiment. Throws dpd::InputError / dpd::InstabilityError.
Series simulateCompression(const CompressionSetup& s, const ModelVariant& v);

}  // namespace modelGap

#endif
