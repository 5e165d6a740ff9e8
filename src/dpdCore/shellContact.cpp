// SPDX-License-Identifier: GPL-3.0-or-later
// Shell-shell contact: the law on each (vertex, other body) pair found by
// ShellPairList (see shellContact.h).
#include "shellContact.h"

#include <cmath>
#include <sstream>

namespace dpd {

ShellContact::ShellContact(double range, double strength) : range_(range), strength_(strength) {
  if (!(range > 0.0) || !std::isfinite(range) || !(strength > 0.0) || !std::isfinite(strength)) {
    std::ostringstream msg;
    msg << "ShellContact: range = " << range << " and strength = " << strength
        << " must both be positive and finite";
    throw InputError(msg.str());
  }
}

ContactResult ShellContact::addForces(const std::vector<ContactSurface>& surfaces,
                                      const std::vector<Points*>& F) {
  ShellProximity::checkInputs(surfaces, F, "ShellContact");
  return addForces(pairs_.update(surfaces, searchRange(), "ShellContact"), F);
}

ContactResult ShellContact::addForces(const std::vector<VertexPair>& pairs,
                                      const std::vector<Points*>& F) const {
  ContactResult res;
  const double r = range_, F0 = strength_, reported = searchRange();
  for (const VertexPair& p : pairs) {
    const ShellPair& e = p.e;
    if (e.d >= reported) continue;
    const double s = e.s;
    res.minDistance = std::min(res.minDistance, s);
    if (e.d >= r) continue;
    ++res.pairs;
    double mag;  // -U'(s)
    if (s >= 0.0) {
      const double u = 1.0 - s / r;
      res.energy += F0 * r / 3.0 * u * u * u;
      mag = F0 * u * u;
    } else {
      res.energy += F0 * r / 3.0 - F0 * s;
      mag = F0;
    }
    if (!e.hasDirection) continue;
    const Vec3 f = mag * e.g;
    F[p.a]->col(p.i) += f;
    Points& Fb = *F[e.body];
    for (int j = 0; j < 3; ++j) Fb.col(e.v[j]) -= e.w[j] * f;
  }
  return res;
}

}  // namespace dpd
