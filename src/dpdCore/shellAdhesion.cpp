// SPDX-License-Identifier: GPL-3.0-or-later
// Shell-shell adhesion: the cut-off Morse law on each (vertex, other body)
// pair found by ShellPairList (see shellAdhesion.h).
#include "shellAdhesion.h"

#include <cmath>
#include <sstream>

namespace dpd {

namespace {

// m(s) = (1 - e)^2 - 1 = e (e - 2) and m'(s) = 2 e (1 - e) / rho, with
// e = exp(-(s - s0)/rho).
inline void morse(double s, double s0, double rho, double& m, double& dm) {
  const double e = std::exp(-(s - s0) / rho);
  m = e * (e - 2.0);
  dm = 2.0 * e * (1.0 - e) / rho;
}

}  // namespace

ShellAdhesion::ShellAdhesion(const AdhesionParameters& p) : p_(p) {
  const double eps = p.energyPerArea, s0 = p.gap, rho = p.width, sc = p.cutoff;
  const bool finite =
      std::isfinite(eps) && std::isfinite(s0) && std::isfinite(rho) && std::isfinite(sc);
  if (!finite || !(eps > 0.0) || !(rho > 0.0) || !(s0 >= 0.0) || !(sc > s0)) {
    std::ostringstream msg;
    msg << "ShellAdhesion: energyPerArea = " << eps << ", gap = " << s0 << ", width = " << rho
        << ", cutoff = " << sc
        << ": all must be finite, energyPerArea > 0, width > 0, gap >= 0, cutoff > gap";
    throw InputError(msg.str());
  }
  morse(sc, s0, rho, mc_, dmc_);
  double m0, dm0;
  morse(0.0, s0, rho, m0, dm0);
  U0_ = m0 - mc_ + sc * dmc_;
  dU0_ = dm0 - dmc_;
  if (!std::isfinite(U0_) || !std::isfinite(dU0_)) {
    std::ostringstream msg;
    msg << "ShellAdhesion: gap / width = " << s0 / rho
        << " is too large: the Morse energy at contact is not finite";
    throw InputError(msg.str());
  }
}

void ShellAdhesion::law(double s, double& U, double& minusDU) const {
  if (s < 0.0) {
    U = U0_ + s * dU0_;
    minusDU = -dU0_;
    return;
  }
  double m, dm;
  morse(s, p_.gap, p_.width, m, dm);
  U = m - mc_ - (s - p_.cutoff) * dmc_;
  minusDU = dmc_ - dm;
}

ContactResult ShellAdhesion::addForces(const std::vector<ContactSurface>& surfaces,
                                       const std::vector<double>& vertexArea,
                                       const std::vector<Points*>& F) {
  ShellProximity::checkInputs(surfaces, F, "ShellAdhesion");
  const int numBodies = static_cast<int>(surfaces.size());
  if (static_cast<int>(vertexArea.size()) != numBodies)
    throw InputError("ShellAdhesion: one vertex area per surface expected");
  for (int b = 0; b < numBodies; ++b)
    if (!(vertexArea[b] >= 0.0) || !std::isfinite(vertexArea[b])) {
      std::ostringstream msg;
      msg << "ShellAdhesion: the vertex area of body " << b << " is " << vertexArea[b]
          << ", expected finite and >= 0";
      throw InputError(msg.str());
    }
  return addForces(pairs_.update(surfaces, p_.cutoff, "ShellAdhesion"), vertexArea, F);
}

ContactResult ShellAdhesion::addForces(const std::vector<VertexPair>& pairs,
                                       const std::vector<double>& vertexArea,
                                       const std::vector<Points*>& F) const {
  ContactResult res;
  const double halfEps = 0.5 * p_.energyPerArea;
  for (const VertexPair& p : pairs) {
    const ShellPair& e = p.e;
    if (e.d >= p_.cutoff) continue;
    res.minDistance = std::min(res.minDistance, e.s);
    ++res.pairs;
    const double scale = halfEps * vertexArea[p.a];  // (eps/2) a_i
    double U, minusDU;
    law(e.s, U, minusDU);
    res.energy += scale * U;
    if (!e.hasDirection) continue;
    const Vec3 f = (scale * minusDU) * e.g;
    F[p.a]->col(p.i) += f;
    Points& Fb = *F[e.body];
    for (int j = 0; j < 3; ++j) Fb.col(e.v[j]) -= e.w[j] * f;
  }
  return res;
}

}  // namespace dpd
