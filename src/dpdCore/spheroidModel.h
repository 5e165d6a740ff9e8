// The DPD spheroid: a triangulated viscoelastic shell around a core of free
// DPD particles (paper sec. 2.3-2.5), advanced by the modified
// velocity-Verlet scheme (Groot & Warren 1997).
//
// Description
//     Particles 0 .. Nv-1 are the shell's vertices, Nv .. Nv+Nc-1 the core.
//     The force on them (paper eq. 1) is the sum of
//       - the membrane's conservative forces, f = -dV/dx (eqs. 7-14, with
//         the corrections in membraneForces.h): in-plane law, bending,
//         area and volume constraints;
//       - the membrane viscosity and its random force on every edge
//         (eqs. 3-5, membraneViscosity.h);
//       - DPD pair forces (eq. 2 + Groot-Warren dissipative and random
//         forces) core-core and core-vertex; vertex-vertex pairs interact
//         only through the membrane terms. The pairs come from a Verlet
//         list with a skin (verletList.h, options.neighbourSkin), rebuilt
//         only when a particle moved more than skin/2; its canonical order
//         makes the run bitwise the same for any skin (corePairRow.h);
//       - the penalty force of eq. 6 and the bounce-back safeguard
//         (shellContainment.h), which keep the core inside;
//       - external forces: a patch load (patchLoad.h) and/or a callback set
//         by a coupling (the fluid), called once per force evaluation.
//     All of these act in pairs or sum to zero except the external forces,
//     so without them momentum is conserved to round-off.
//
//     Everything is in model units (unitScaling.h). The state needed to
//     continue a run is (x, v, step, seed): the random numbers are
//     counter-based. The references of the elastic terms are rebuilt from
//     the constructor's shell and params.prestress (prestress.h), not read
//     from the state: a restart builds the model as the run did.
//
//     Speed (bench/README.md): the membrane's spring, bending and
//     viscosity terms run in one pass over the edges (membraneEdgeForces.h),
//     two edges (or triangles) at a time in SSE2 lanes (simdPack.h); the
//     core's pair values eight at a time where the CPU has AVX-512
//     (dpdPairValues.h, kernelChoice.h), with the same results.
//
// SourceFiles
//     spheroidModel.cpp (set-up), spheroidModelStep.cpp (step, forces),
//     spheroidModelShare.cpp (the pair work shared among ranks),
//     spheroidModelState.cpp (restart, finiteness, observables)
#ifndef DPDCORE_SPHEROIDMODEL_H
#define DPDCORE_SPHEROIDMODEL_H

#include <functional>
#include <memory>

#include "areaConstraint.h"
#include "cellList.h"
#include "dpdPairForce.h"
#include "membraneForces.h"
#include "membraneViscosity.h"
#include "patchLoad.h"
#include "spheroidParameters.h"
#include "slabPartition.h"
#include "velocityVerlet.h"
#include "verletList.h"
#include "wlcPowSpring.h"
#include "workShare.h"

namespace dpd {

enum class MembraneLaw { WlcPow, NeoHookean, Skalak };

// Spontaneous angle of the bending hinges (bendingForce.h):
//   Fedosov        one angle, params.theta0 (Fedosov's theta0(Nv) of a sphere);
//   ReferenceShape each hinge's angle on the reference shell, so that the
//                  reference shape is bending-stress-free (as the per-edge
//                  rest lengths make it stress-free for the springs). For a
//                  shell that is not a sphere, e.g. the biconcave red cell.
enum class SpontaneousAngle { Fedosov, ReferenceShape };

struct SpheroidModelOptions {
  MembraneLaw law = MembraneLaw::WlcPow;
  double skalakC = 1.0;  // Skalak's area-dilation parameter C
  SpringRestLength restLength = SpringRestLength::PerEdge;  // stress-free initial shape
  AreaReference areaReference = AreaReference::PerTriangle;
  SpontaneousAngle spontaneousAngle = SpontaneousAngle::Fedosov;
  double penaltyRange = -1.0;  // delta of eq. 6 [model length]; < 0: rc / 4
  double lambda = 0.5;         // velocity-Verlet lambda (Groot-Warren)
  // Skin of the core's pair list [model length] (verletList.h); < 0: rc / 10.
  // It changes only the speed: the trajectory is bitwise the same for any skin.
  double neighbourSkin = -1.0;
  std::uint64_t seed = 1;
};

// Potential energies of the last force evaluation (model units). The
// kinetic side is not stored: shellTemperature() / coreTemperature() give it
// when asked (a sum over all particles, not worth doing every step).
struct SpheroidEnergies {
  EnergyBreakdown membrane;
  double corePairs = 0.0;  // conservative DPD energy, eq. 2
};

// Time [s, steady clock] spent in each phase of the force evaluations and
// step(), summed over the steps: the membrane forces (shell), the core pairs with the
// containment penalty, their all-gather among ranks (setWorkShare; with
// the wait for the slowest rank), the bounce-back, the external callback
// (load and coupling) and the integrator's drift and kick
struct StepTimes {
  double shell = 0, corePairs = 0, pairExchange = 0, bounceBack = 0, external = 0,
         integrator = 0;
};

class SpheroidModel {
 public:
  // External force callback: adds forces to f (3 x (Nv + Nc)) for the
  // particles at (x, v) at model time t.
  using ExternalForce =
      std::function<void(const Points& x, const Points& v, double t, Points& f)>;

  // shell: the initial shape in model units, checked to be a closed,
  // outward-oriented surface; stress-free unless params.prestress = alpha > 0,
  // when the elastic terms take the shell scaled by 1/(1 + alpha) about its
  // vertex centroid as their reference and the volume constraint keeps the
  // shell's own volume (prestress.h). The core is filled at random (seeded)
  // inside the shell with params.numCoreParticles particles when
  // params.hasCore, and all velocities drawn from Maxwell-Boltzmann at
  // params.kBT, zero net momentum. Throws InputError for a bad prestress
  // (or one that starts the WLC-POW springs at or past lmax).
  SpheroidModel(const ModelParameters& params, const TriMesh& shell,
                const SpheroidModelOptions& options = {});

  void setLoad(PatchLoad load) { load_ = std::move(load); }
  // Share the core's pair work among the ranks that each step this model
  // together (workShare.h): each rank sums the pair forces on its slab of
  // the particles (slabPartition.h) in the serial order, then one
  // all-gather per force evaluation. Bitwise the serial run on any number
  // of ranks; the membrane and the integrator stay replicated.
  void setWorkShare(WorkShare share);
  void setExternalForce(ExternalForce f) { external_ = std::move(f); }

  // One time step dt. Throws InstabilityError on NaN or a spring past lmax.
  // The model is then left in the failed, partly advanced state and must
  // not be stepped on: it does not keep a copy of the previous state (that
  // would cost a copy of x, v and f every step). A caller that needs the
  // last good state keeps it, as src/spheroidModels/dpdSpheroid does (it
  // copies the state after every successful step it may have to write).
  void step();
  void advance(long numSteps) {
    for (long n = 0; n < numSteps; ++n) step();
  }

  // Restart from positions, velocities and the forces of the last
  // evaluation (all particles) and the step count: the run then continues
  // exactly as the uninterrupted one would have.
  void setState(const Points& x, const Points& v, const Points& f, std::uint64_t step);

  int numShell() const { return nv_; }
  int numCore() const { return nc_; }
  double timeStep() const { return vv_.dt(); }
  std::uint64_t stepCount() const { return step_; }
  double time() const { return static_cast<double>(step_) * vv_.dt(); }
  std::uint64_t seed() const { return options_.seed; }
  const ModelParameters& parameters() const { return params_; }
  const SpheroidModelOptions& options() const { return options_; }

  const Points& positions() const { return s_.x; }
  const Points& velocities() const { return s_.v; }
  const Points& forces() const { return s_.f; }
  const std::vector<Triangle>& triangles() const { return membrane_->triangles(); }
  const MeshTopology& topology() const { return topo_; }
  TriMesh shell() const;  // current shell as a mesh
  const SpheroidEnergies& energies() const { return energies_; }

  // The CPU time of the phases of step() so far (StepTimes)
  const StepTimes& stepTimes() const { return times_; }

  // Kinetic temperatures (equipartition, 3 dof per particle, velocities
  // relative to the group's mean) of the shell and of the core.
  double shellTemperature() const;
  double coreTemperature() const;
  Vec3 totalMomentum() const;
  // Core particles outside the shell by the exact winding-number test
  // (costs Nc x Nt: call it at write times, not every step).
  int countLeakedCore() const;
  // The core's pair list (for diagnostics: numBuilds(), numPairs()).
  const VerletList& pairList() const { return pairs_; }

 private:
  void computeForces(const Points& x, const Points& v, Points& f);
  void pairForces(const Points& x, const Points& v, Points& f);
  void shareRows(const Points& x);       // spheroidModelShare.cpp
  void gatherPairForces(Points& f);      // spheroidModelShare.cpp
  void bounceBack();
  void fillCore();
  void relaxCore();
  void checkFinite() const;

  ModelParameters params_;
  SpheroidModelOptions options_;
  int nv_ = 0, nc_ = 0;
  MeshTopology topo_;
  std::unique_ptr<MembraneForceSet> membrane_;
  MembraneViscosityParams viscosity_;
  DpdPairParams corePair_;
  double penaltyStrength_ = 0.0, penaltyRange_ = 0.0;
  PatchLoad load_;
  ExternalForce external_;

  VelocityVerlet vv_;
  ParticleState s_;
  std::uint64_t step_ = 0;
  SpheroidEnergies energies_;
  StepTimes times_;

  // Scratch, sized once
  Points xShell_, fShell_, normal_;
  CellList cells_;  // core relaxation at set-up
  VerletList pairs_;
  double neighbourSkin_ = 0.0;
  // A batch of rows' pairs within rc, and their values (pairForces)
  std::vector<int> hitI_, hitJ_, rowI_, rowEnd_;
  std::vector<double> hitX_, hitY_, hitZ_, hitR2_;
  std::vector<double> pairGx_, pairGy_, pairGz_, pairE_, pairVirial_;
  std::vector<int> nearestVertex_;
  std::vector<double> nearestR2_;
  // The shared pair work (setWorkShare): this rank's rows of the pair list
  // (the pairs with an end in its slab), each row's energy, the exchange
  WorkShare share_;
  SlabPartition slabs_;
  bool rowsShared_ = false;
  std::vector<int> shareRowStart_, shareNeighbours_, shareCounts_;
  std::vector<double> rowEnergy_, shareSend_, shareRecv_;
};

}  // namespace dpd

#endif
