// Modified velocity-Verlet time integration (Groot & Warren 1997, J Chem
// Phys 107:4423, eq. 16).
//
// Description
//     With a = f/m the acceleration from the last force evaluation:
//
//         x     <- x + dt v + dt^2/2 a
//         v~    <- v + lambda dt a                (predicted velocity)
//         f_new  = F(x, v~)                       (caller's force function)
//         v     <- v + dt/2 (a + f_new/m)
//
//     lambda = 1/2 (the default) is the standard velocity-Verlet scheme:
//     time-reversible and symplectic for conservative forces, and the same
//     as LAMMPS's fix nve, so results compare one to one (the unit test
//     DpdFluid.PressureAndTemperatureMatchLammps). Groot & Warren found
//     lambda = 0.65 to cancel the O(dt) temperature error of their fluid at
//     dt = 0.04, but the optimum depends on gamma and the force field
//     (Nikunen, Karttunen & Vattulainen 2003), and lambda != 1/2 gives up
//     time reversibility of the conservative part. At dt = 0.01 the error
//     at lambda = 1/2 is small (the kinetic T of the Groot-Warren fluid
//     against dt and lambda: doc/notes.md, bench/README.md), so we keep the
//     standard scheme as default; lambda is a parameter.
//
//     The force is a template parameter, called once per step:
//         force(const Points& x, const Points& vTilde, Points& f)
//     f is zeroed before the call and the force function ADDS into it (as
//     every kernel of the core does). No virtual call, no std::function.
//
// Usage
//     VelocityVerlet vv(0.01);            // dt, lambda = 0.5
//     vv.initForces(state, force);       // once: f at t = 0
//     for (...) vv.step(state, force);
//
// SourceFiles
//     velocityVerlet.cpp
#ifndef DPDCORE_VELOCITYVERLET_H
#define DPDCORE_VELOCITYVERLET_H

#include "types.h"

namespace dpd {

// Positions, velocities and forces of N particles (3 x N each).
struct ParticleState {
  Points x, v, f;           // f: force of the last evaluation, at (x, v~)
  Eigen::VectorXd invMass;  // 1/m per particle; empty = all masses 1
  Points vTilde;            // scratch for v~ (used only if lambda != 1/2)

  int size() const { return static_cast<int>(x.cols()); }
  // Sets all of x, v, f to zero for n particles, unit masses.
  void resize(int n) {
    x.setZero(3, n);
    v.setZero(3, n);
    f.setZero(3, n);
    invMass.resize(0);
  }
};

class VelocityVerlet {
 public:
  // Throws InputError unless dt > 0 and 0 <= lambda <= 1.
  explicit VelocityVerlet(double dt, double lambda = 0.5);

  double dt() const { return dt_; }
  double lambda() const { return lambda_; }

  // f = F(x, v): the forces before the first step.
  template <class ForceFn>
  void initForces(ParticleState& s, ForceFn&& force) const {
    check(s);
    s.f.setZero(3, s.size());
    force(static_cast<const Points&>(s.x), static_cast<const Points&>(s.v), s.f);
  }

  template <class ForceFn>
  void step(ParticleState& s, ForceFn&& force) const {
    drift(s);
    const Points& vt = predictsSeparately() ? s.vTilde : s.v;
    s.f.setZero();
    force(static_cast<const Points&>(s.x), vt, s.f);
    kick(s);
  }

  // The two halves of step(), for callers that need to act in between.
  // drift: x += dt v + dt^2/2 a, v += dt/2 a, and v~ (see predictedVelocity).
  void drift(ParticleState& s) const;
  // kick: v += dt/2 f/m with the new forces.
  void kick(ParticleState& s) const;
  // v~ after drift(): s.v itself when lambda = 1/2, else s.vTilde.
  bool predictsSeparately() const { return lambda_ != 0.5; }

  // Throws InputError if the sizes of x, v, f, invMass disagree.
  static void check(const ParticleState& s);

 private:
  double dt_, lambda_;
};

}  // namespace dpd

#endif
