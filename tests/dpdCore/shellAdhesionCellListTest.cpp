// SPDX-License-Identifier: GPL-3.0-or-later
// Shell-shell adhesion (shellAdhesion.h): the cell list against an
// all-pairs reference, no self-interaction, nothing beyond the cut-off
// (the law itself: shellAdhesionTest.cpp).
#include "shellAdhesion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "shellTestSupport.h"

namespace {

using namespace shellTest;

// The law summed over all (vertex, other body) pairs, every triangle tried.
Outcome bruteForce(const AdhesionParameters& p, const std::vector<Body>& bodies) {
  return allPairs(bodies, [&](const Body& body, const NearestPoint& q,
                              ContactResult& res) -> std::optional<double> {
    if (q.d >= p.cutoff) return std::nullopt;
    const Law law{p, body.area};
    res.minDistance = std::min(res.minDistance, q.s);
    res.energy += law.U(q.s);
    return -law.dU(q.s);
  });
}

}  // namespace

// Three shells and a cloud of lone points at random: the cell list gives
// the all-pairs answer, again on a second call after a smaller one, and
// with a small body far away added.
TEST(ShellAdhesion, CellListMatchesAllPairs) {
  const AdhesionParameters p{0.9, 0.03, 0.04, 0.2};
  std::vector<Body> bodies = threeShellsAndACloud(1.95, 2.15);
  bodies[3].area = 0.05;  // the lone points'
  ShellAdhesion adhesion(p);
  const Outcome ref = bruteForce(p, bodies);
  ASSERT_GT(ref.res.pairs, 80);
  ASSERT_LT(ref.res.minDistance, 0.0);
  expectCellListMatches(adhesion, bodies, ref, 1e-12 * std::abs(ref.res.energy));
}

// A shell folded flat onto itself alone: no force. Two shells farther
// apart than s_c: none either.
TEST(ShellAdhesion, NoSelfInteractionAndNothingBeyondTheCutoff) {
  const AdhesionParameters p{1.0, 0.02, 0.02, 0.1};
  ShellAdhesion adhesion(p);
  expectNoSelfInteraction(adhesion);

  // faces inside the spheres by at most the sagitta of an edge
  const Outcome apart = evaluate(adhesion, {sphere(400, 1.0, Vec3::Zero(), 0.0, 12),
                                            sphere(400, 1.0, Vec3(2.0 + 1.05 * p.cutoff, 0, 0), 0.0, 13)});
  EXPECT_EQ(apart.res.pairs, 0);
  EXPECT_EQ(apart.res.energy, 0.0);
  EXPECT_EQ(maxForce(apart), 0.0);
  const Outcome near = evaluate(adhesion, {sphere(400, 1.0, Vec3::Zero(), 0.0, 12),
                                           sphere(400, 1.0, Vec3(2.0 + p.gap, 0, 0), 0.0, 13)});
  EXPECT_GT(near.res.pairs, 0);
  EXPECT_LT(near.res.energy, 0.0);
}
