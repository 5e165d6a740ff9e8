// SPDX-License-Identifier: GPL-3.0-or-later
// Cell-cell adhesion: an attractive Morse potential between the shells of
// different bodies, so that a cluster of cells holds together and can
// still rearrange (Morse adhesion between cell membranes as in Liu et al.
// 2004, and Fedosov, Caswell & Karniadakis 2011).
//
// Description
//     For each vertex x_i of body a and each other body b, s is the signed
//     distance of x_i to b's surface (nearest point p on T, s > 0 outside
//     b; shellProximity.h) and a_i the fixed area of a vertex of a, given
//     by the caller (e.g. A0/N_a, not recomputed, so that F is the exact
//     gradient). With eps = energy per area, s0 = gap, rho = width and
//     s_c = cut-off, the Morse law
//
//         u(s) = (eps/2) a_i [(1 - exp(-(s - s0)/rho))^2 - 1]
//
//     is cut off by shifting the force (U and U' vanish at s_c):
//
//         U(s) = u(s) - u(s_c) - (s - s_c) u'(s_c)     0 <= s < s_c
//         U(s) = U(0) + s U'(0)                        s < 0 (inside b)
//         U(s) = 0                                     s >= s_c
//
//     Inside b the force stays the bounded -U'(0) > 0, outward: adhesion
//     never pulls a vertex further in (repulsion is ShellContact's job).
//     U is C1 at s = 0 and at s = s_c. The factor 1/2: each facing pair of
//     patches is counted from both sides (a on b and b on a), so two
//     parallel patches of area A at the gap s0 have E = -eps A (1 - delta),
//     delta = e_c (2 - e_c) + 2 (s_c - s0)/rho e_c (1 - e_c), e_c =
//     exp(-(s_c - s0)/rho): the cut-off's price, small for s_c - s0 >> rho.
//     The shift also moves the force's zero from s0 to s* (u'(s*) =
//     u'(s_c), s* - s0 ~ rho e_c): repulsion below s*, attraction above.
//     F_i = -U'(s) g on the vertex (g = ds/dx_i), -w_k F_i on T's vertices
//     k by the barycentric weights of p: sum F = 0 and sum x × F = 0.
//
//     Pairs are those with d = |s| < s_c (a vertex deeper than s_c inside b
//     is not seen, as in ShellContact); minDistance is the smallest s among
//     them. Cost O(N), buffers resized and never shrunk, not for two
//     threads at once (ShellPairList, shellPairList.h; a caller may share
//     one list, found out to at least s_c, between several laws).
//
// Usage (any consistent units)
//     ShellAdhesion adhesion({eps, s0, rho, sc});
//     std::vector<double> area{A0 / n0, A1 / n1};
//     ContactResult res = adhesion.addForces(surfaces, area, F);  // F += forces
//
// SourceFiles
//     shellAdhesion.cpp (the search: shellPairList.cpp)
#ifndef DPDCORE_SHELLADHESION_H
#define DPDCORE_SHELLADHESION_H

#include <vector>

#include "shellPairList.h"

namespace dpd {

struct AdhesionParameters {
  double energyPerArea, gap, width, cutoff;  // eps, s0, rho, s_c (consistent units)
};

class ShellAdhesion {
 public:
  // Throws InputError unless all are finite, eps > 0, rho > 0, s0 >= 0,
  // s_c > s0, and U(0) is finite.
  explicit ShellAdhesion(const AdhesionParameters& p);

  const AdhesionParameters& parameters() const { return p_; }

  // Adds the adhesion forces to (*F[b]) (3 x n_b each, the layout of
  // surfaces[b].x; not zeroed here). vertexArea[b]: the fixed area a_i of
  // each vertex of body b (finite, >= 0). Throws InputError if F or
  // vertexArea do not match the surfaces or a triangle index is out of
  // range, InstabilityError if a position is not finite.
  ContactResult addForces(const std::vector<ContactSurface>& surfaces,
                          const std::vector<double>& vertexArea,
                          const std::vector<Points*>& F);

  // The same on pairs found out to at least s_c (those beyond it are
  // skipped), for the surfaces that F and vertexArea match (not checked).
  ContactResult addForces(const std::vector<VertexPair>& pairs,
                          const std::vector<double>& vertexArea,
                          const std::vector<Points*>& F) const;

 private:
  // U(s) and -U'(s) per (eps/2) a_i, for s < s_c.
  void law(double s, double& U, double& minusDU) const;

  AdhesionParameters p_;
  double mc_, dmc_;  // m(s_c), m'(s_c), m(s) = (1 - exp(-(s - s0)/rho))^2 - 1
  double U0_, dU0_;  // U(0), U'(0) per (eps/2) a_i
  ShellPairList pairs_;
};

}  // namespace dpd

#endif  // DPDCORE_SHELLADHESION_H
