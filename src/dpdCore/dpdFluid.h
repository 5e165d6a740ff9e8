// A periodic box of plain DPD fluid (Groot & Warren 1997, J Chem Phys
// 107:4423): the system of the unit tests and of bench/dpdFluidBench.cpp,
// and the template for how a model drives the kernels of the core:
//
//     state (x, v, f as 3 x N Points) -> VelocityVerlet::step(state, force)
//     force = cell list build + one sweep over the cells' pairs: their
//             values a cell at a time (dpdPairValues.h, dpdPairForce.h's
//             formula, counter-RNG noise), then the sums in list order.
//
// Description
//     N = numParticles particles in a cube of side L = (N / density)^(1/3),
//     unit masses, pair force dpdPairForce.h with sigma = sqrt(2 gamma kBT),
//     modified velocity-Verlet with lambda (velocityVerlet.h). The noise of
//     pair (i, j) at force evaluation n (n = 0 before the first step, n = k
//     after step k) is CounterRng(seed, n, rngStream::dpdPair) keyed by the
//     particles' identities, so a run is reproducible from (seed, step)
//     whatever the cell order, thread count or sortEvery.
//
//     Every sortEvery steps the particle arrays are permuted into cell
//     order (like LAMMPS's atom_modify sort) so that the neighbour sweep
//     reads memory nearly sequentially; identities (ids()) travel along.
//
//     Initial state: positions uniform in the box, velocities Gaussian with
//     variance kBT per component, total momentum removed.
//
//     Observables: kineticTemperature() = sum_i m v_i^2 / (3 N - 3) (total
//     momentum is conserved, 3 degrees of freedom fewer); pressure() =
//     (sum_i m v_i^2 + sum_pairs x_ij . F_ij) / (3 V), virial of all pair
//     forces (C + D + R, as LAMMPS) of the last force evaluation;
//     potentialEnergy() = sum_pairs a rc/2 (1 - r/rc)^2 (no factor 1/2).
//
// SourceFiles
//     dpdFluid.cpp
#ifndef DPDCORE_DPDFLUID_H
#define DPDCORE_DPDFLUID_H

#include "cellList.h"
#include "dpdPairForce.h"
#include "types.h"
#include "velocityVerlet.h"

#include <cstdint>
#include <vector>

namespace dpd {

struct DpdFluidParams {
  int numParticles = 3000;
  double density = 3.0;   // particles per rc^3 (rc = 1)
  double a = 25.0;        // conservative amplitude
  double gamma = 4.5;     // friction
  double kBT = 1.0;       // temperature
  double rc = 1.0;        // cutoff
  double wPower = 1.0;    // w^R = (1 - r/rc)^wPower
  double dt = 0.01;       // time step
  double lambda = 0.5;    // velocity-Verlet lambda
  std::uint64_t seed = 1;
  int sortEvery = 20;     // permute arrays into cell order every n steps (0: never)
};

class DpdFluid {
 public:
  // Throws InputError on invalid parameters (numParticles < 2, density
  // <= 0, box side < 3 rc, and those of the pair force and integrator).
  explicit DpdFluid(const DpdFluidParams& p);

  void step();
  void run(int numSteps) {
    for (int k = 0; k < numSteps; ++k) step();
  }

  double kineticTemperature() const;
  Vec3 totalMomentum() const;
  double pressure() const;
  double potentialEnergy() const { return energy_; }

  std::uint64_t stepCount() const { return step_; }
  double boxLength() const { return L_; }
  int size() const { return state_.size(); }
  const ParticleState& state() const { return state_; }
  // ids()[i] = identity of the particle now stored in column i.
  const std::vector<int>& ids() const { return id_; }
  const DpdPairParams& pairParams() const { return pair_; }
  const DpdFluidParams& params() const { return p_; }

  // The force function handed to the integrator: f += F(x, v) with the
  // noise of force evaluation number step_.
  void computeForces(const Points& x, const Points& v, Points& f);

 private:
  void sortParticles();

  DpdFluidParams p_;
  DpdPairParams pair_;
  VelocityVerlet vv_;
  double L_;
  std::uint64_t step_ = 0;
  ParticleState state_;
  std::vector<int> id_;
  CellList cells_;
  double energy_ = 0.0, virial_ = 0.0;
  // Sorted-order scratch (reused every step).
  std::vector<double> vxs_, vys_, vzs_, fxs_, fys_, fzs_;
  std::vector<double> gxs_, gys_, gzs_, es_, virs_;  // pair values of one cell
  std::vector<int> ids_;
  Points tmp_;
  std::vector<int> tmpId_;
};

}  // namespace dpd

#endif
