// Modified velocity-Verlet: the particle loops (see velocityVerlet.h).
#include "velocityVerlet.h"

#include <cmath>
#include <sstream>

namespace dpd {

VelocityVerlet::VelocityVerlet(double dt, double lambda) : dt_(dt), lambda_(lambda) {
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    std::ostringstream msg;
    msg << "VelocityVerlet: dt = " << dt << " must be positive and finite";
    throw InputError(msg.str());
  }
  if (!(lambda >= 0.0 && lambda <= 1.0)) {
    std::ostringstream msg;
    msg << "VelocityVerlet: lambda = " << lambda
        << " must be in [0, 1] (0.5 = standard velocity-Verlet, Groot-Warren use 0.65)";
    throw InputError(msg.str());
  }
}

void VelocityVerlet::check(const ParticleState& s) {
  const auto n = s.x.cols();
  if (s.v.cols() != n || s.f.cols() != n || (s.invMass.size() != 0 && s.invMass.size() != n)) {
    std::ostringstream msg;
    msg << "VelocityVerlet: sizes disagree: x has " << n << " columns, v " << s.v.cols()
        << ", f " << s.f.cols() << ", invMass " << s.invMass.size() << " (0 or N)";
    throw InputError(msg.str());
  }
}

void VelocityVerlet::drift(ParticleState& s) const {
  check(s);
  const double h = 0.5 * dt_, h2 = 0.5 * dt_ * dt_, ld = lambda_ * dt_;
  const int n = s.size();
  if (predictsSeparately()) s.vTilde.resize(3, n);
  double* __restrict x = s.x.data();
  double* __restrict v = s.v.data();
  const double* __restrict f = s.f.data();
  double* __restrict vt = predictsSeparately() ? s.vTilde.data() : nullptr;
  const bool unit = s.invMass.size() == 0;
  if (unit && !vt) {
    // Unit masses, lambda = 1/2 (the common case): one flat loop over 3N
    // numbers, the same operations as below (a = f).
    for (int d = 0; d < 3 * n; ++d) {
      x[d] += dt_ * v[d] + h2 * f[d];
      v[d] += h * f[d];
    }
    return;
  }
  for (int i = 0; i < n; ++i) {
    const double im = unit ? 1.0 : s.invMass[i];
    for (int d = 3 * i; d < 3 * i + 3; ++d) {
      const double a = f[d] * im;
      x[d] += dt_ * v[d] + h2 * a;
      if (vt) vt[d] = v[d] + ld * a;
      v[d] += h * a;
    }
  }
}

void VelocityVerlet::kick(ParticleState& s) const {
  const double h = 0.5 * dt_;
  const int n = s.size();
  double* __restrict v = s.v.data();
  const double* __restrict f = s.f.data();
  const bool unit = s.invMass.size() == 0;
  if (unit) {
    for (int d = 0; d < 3 * n; ++d) v[d] += h * f[d];
    return;
  }
  for (int i = 0; i < n; ++i) {
    const double hm = unit ? h : h * s.invMass[i];
    for (int d = 3 * i; d < 3 * i + 3; ++d) v[d] += hm * f[d];
  }
}

}  // namespace dpd
