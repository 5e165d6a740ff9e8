// SPDX-License-Identifier: GPL-3.0-or-later
// Short-range repulsion between the shells of different bodies, so that two
// deformable spheroids in a flow never cross each other.
//
// Description
//     For each vertex x_i of body a and each other body b, p is the nearest
//     point to x_i on b's closed triangulated surface (the minimum over b's
//     triangles of the point-triangle closest point, Ericson 2005, Real-Time
//     Collision Detection, sec. 5.1.5), d = |x_i - p|, and the signed
//     distance s = +d if (x_i - p) . n_T >= 0, else -d (n_T the outward
//     normal of the triangle T that gives p; s < 0: x_i inside b). With
//     range r and strength F0:
//
//         U(s) = F0 r/3 (1 - s/r)^3     0 <= s < r
//         U(s) = F0 r/3 - F0 s          s < 0 (inside: bounded force F0)
//         U(s) = 0                      s >= r
//
//     U is C1 at s = 0 and C2 at s = r. F_i = -U'(s) g, g the unit vector
//     of ds/dx_i (+-(x_i - p)/d; n_T where d = 0), so |F_i| = F0 (1 - s/r)^2
//     for 0 <= s < r; the reaction -w_k F_i goes to the vertices k of T by
//     the barycentric weights w_k of p. The forces are minus the gradient
//     of E = sum over (i, b) of U(s_i,b); their sum and their torque
//     sum x × F are zero (F_i is parallel to x_i - p = x_i - sum w_k x_k).
//
//     Detection: only pairs with d < r act; a vertex inside b is seen as
//     long as it is within r of b's surface (deeper penetration is not
//     looked for). The sign uses the face normal of T, which is exact on a
//     smooth shell; where p lies on an edge or a corner whose neighbouring
//     faces turn by more than 90 degrees it can misjudge the side.
//     Vertices never interact with their own body; a body without
//     triangles (a lone point) acts as the vertex side only.
//
//     Cost O(N): the pairs are ShellPairList's (a cell list over the
//     triangles, shellPairList.h), found out to searchRange() = 2 r or
//     given by a caller that shares one list between several laws.
//     minDistance is the smallest s over the (vertex, other body) pairs
//     with d < searchRange(), so that a gap a little wider than r, or a
//     penetration a little deeper than r (which no longer acts), is still
//     reported. Buffers are members, resized and never shrunk: no
//     allocation once the sizes are stable. Not for use by two threads at
//     once.
//
// Usage (any consistent units)
//     ShellContact contact(range, strength);
//     std::vector<ContactSurface> s{{&x0, &tri0}, {&x1, &tri1}};
//     std::vector<Points*> F{&f0, &f1};              // f_b += contact forces
//     ContactResult res = contact.addForces(s, F);
//     // or, with pairs found out to at least searchRange() and shared:
//     res = contact.addForces(list.update(s, R, "who"), F);
//
// SourceFiles
//     shellContact.cpp (the search: shellPairList.cpp)
#ifndef DPDCORE_SHELLCONTACT_H
#define DPDCORE_SHELLCONTACT_H

#include <limits>
#include <vector>

#include "shellPairList.h"

namespace dpd {

// ContactSurface and ContactResult: see shellProximity.h.

class ShellContact {
 public:
  // Throws InputError unless range and strength are both finite and > 0.
  ShellContact(double range, double strength);

  double range() const { return range_; }
  double strength() const { return strength_; }
  // Distance out to which minDistance is reported (2 range).
  double searchRange() const { return 2.0 * range_; }

  // Adds the contact forces to (*F[b]) (3 x n_b each, the layout of
  // surfaces[b].x; not zeroed here). Throws InputError if F does not match
  // the surfaces or a triangle index is out of range, InstabilityError if
  // a position is not finite.
  ContactResult addForces(const std::vector<ContactSurface>& surfaces,
                          const std::vector<Points*>& F);

  // The same on pairs found out to at least searchRange() (those beyond
  // it are skipped), for the surfaces that F matches (not checked here).
  ContactResult addForces(const std::vector<VertexPair>& pairs,
                          const std::vector<Points*>& F) const;

 private:
  double range_, strength_;
  ShellPairList pairs_;
};

}  // namespace dpd

#endif  // DPDCORE_SHELLCONTACT_H
