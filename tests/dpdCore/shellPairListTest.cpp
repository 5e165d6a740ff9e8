// SPDX-License-Identifier: GPL-3.0-or-later
// Shell pair list (shellPairList.h): its pairs are the nearest point of each
// other body, every triangle tried; the Verlet skin changes when the list
// is built, never the pairs; one list shared by the contact and the
// adhesion gives each law its own forces; bad input is refused.
#include "shellPairList.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "shellTestSupport.h"

namespace {

using namespace shellTest;
using dpd::ShellPairList;
using dpd::VertexPair;

std::vector<ContactSurface> surfacesOf(const std::vector<Body>& bodies) {
  std::vector<ContactSurface> s;
  for (const Body& b : bodies) s.push_back({&b.x, &b.tri});
  return s;
}

// Every field of two pairs, bitwise.
void expectSamePair(const VertexPair& p, const VertexPair& q) {
  ASSERT_EQ(std::tie(p.a, p.i, p.e.body), std::tie(q.a, q.i, q.e.body));
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(p.e.v[k], q.e.v[k]);
    EXPECT_EQ(p.e.w[k], q.e.w[k]);
  }
  EXPECT_EQ(p.e.d, q.e.d);
  EXPECT_EQ(p.e.s, q.e.s);
  EXPECT_EQ(p.e.g, q.e.g);
  EXPECT_EQ(p.e.hasDirection, q.e.hasDirection);
}

// Moves body b by v_b and every vertex by up to +-amp (step n's noise).
void move(std::vector<Body>& bodies, int n, double amp) {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const dpd::CounterRng rng(100 + b, n, 0);
    const Vec3 v = 0.004 * Vec3(1.0 - b, 0.5 * b, -0.3);
    for (int i = 0; i < bodies[b].x.cols(); ++i)
      bodies[b].x.col(i) +=
          v + amp * (2.0 * Vec3(rng.uniform(i, 0), rng.uniform(i, 1), rng.uniform(i, 2)) -
                     Vec3::Ones());
  }
}

}  // namespace

// Each pair is the nearest point of the other body (all triangles tried),
// every (vertex, other body) nearer than the range has one, sorted.
TEST(ShellPairList, PairsAreTheNearestPointOfEachOtherBody) {
  const std::vector<Body> bodies = threeShellsAndACloud(1.8, 2.0);
  const double range = 0.15;
  ShellPairList list(0.05);
  const std::vector<VertexPair>& pairs = list.update(surfacesOf(bodies), range, "test");
  int expected = 0;
  for (std::size_t a = 0; a < bodies.size(); ++a)
    for (int i = 0; i < bodies[a].x.cols(); ++i)
      for (std::size_t b = 0; b < bodies.size(); ++b)
        if (b != a && !bodies[b].tri.empty() &&
            nearestPoint(bodies[a].x.col(i), bodies[b]).d < range)
          ++expected;
  ASSERT_GT(expected, 50);
  ASSERT_EQ(static_cast<int>(pairs.size()), expected);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const VertexPair& p = pairs[k];
    if (k > 0) {
      const VertexPair& o = pairs[k - 1];
      EXPECT_LT(std::tie(o.a, o.i, o.e.body), std::tie(p.a, p.i, p.e.body));
    }
    const NearestPoint q = nearestPoint(bodies[p.a].x.col(p.i), bodies[p.e.body]);
    EXPECT_NEAR(p.e.d, q.d, 1e-12);
    EXPECT_NEAR(p.e.s, q.s, 1e-12);
    EXPECT_LT((p.e.p - (bodies[p.a].x.col(p.i) - q.xp)).norm(), 1e-12);
  }
}

// Along a trajectory (bodies drifting, vertices jittering), a list with a
// skin is rebuilt only now and then, yet gives bitwise the pairs of a full
// search at every step.
TEST(ShellPairList, SkinChangesWhenItIsBuiltNotThePairs) {
  std::vector<Body> bodies = threeShellsAndACloud(1.8, 2.0);
  const double range = 0.15;
  ShellPairList skinned(0.06), full(0.0);
  const int steps = 60;
  std::size_t seen = 0;
  for (int n = 0; n < steps; ++n) {
    const std::vector<ContactSurface> s = surfacesOf(bodies);
    const std::vector<VertexPair> a = skinned.update(s, range, "test");
    const std::vector<VertexPair>& b = full.update(s, range, "test");
    ASSERT_EQ(a.size(), b.size()) << "step " << n;
    for (std::size_t k = 0; k < a.size(); ++k) expectSamePair(a[k], b[k]);
    seen += a.size();
    move(bodies, n, 0.002);
  }
  EXPECT_GT(seen, 50u * steps);
  EXPECT_EQ(full.builds(), steps);
  EXPECT_GT(skinned.builds(), 1);
  EXPECT_LT(skinned.builds(), steps / 2);
}

// One list, out to the larger of the two laws' ranges, gives the contact
// and the adhesion bitwise the forces of their own searches.
TEST(ShellPairList, SharedListGivesEachLawItsOwnForces) {
  const std::vector<Body> bodies = threeShellsAndACloud(1.8, 2.0);
  ShellContact contact(0.05, 2.0);
  ShellAdhesion adhesion({0.3, 0.02, 0.01, 0.12});
  const std::vector<ContactSurface> s = surfacesOf(bodies);
  ShellPairList list(0.03);
  const std::vector<VertexPair>& pairs = list.update(s, 0.12, "test");
  const Outcome ownC = evaluate(contact, bodies), ownA = evaluate(adhesion, bodies);
  const Outcome sharedC = evaluateWith(bodies, [&](const auto&, const auto&, const auto& F) {
    return contact.addForces(pairs, F);
  });
  const Outcome sharedA = evaluateWith(bodies, [&](const auto&, const auto& area, const auto& F) {
    return adhesion.addForces(pairs, area, F);
  });
  ASSERT_GT(ownC.res.pairs, 10);
  ASSERT_GT(ownA.res.pairs, ownC.res.pairs);
  for (const auto& [own, shared] : {std::pair(&ownC, &sharedC), std::pair(&ownA, &sharedA)}) {
    EXPECT_EQ(own->res.pairs, shared->res.pairs);
    EXPECT_EQ(own->res.energy, shared->res.energy);
    EXPECT_EQ(own->res.minDistance, shared->res.minDistance);
    for (std::size_t b = 0; b < bodies.size(); ++b) EXPECT_EQ(own->F[b], shared->F[b]);
  }
}

// A change in the number of vertices or triangles, or of the range,
// rebuilds the list; so does invalidate().
TEST(ShellPairList, RebuildsWhenTheShellsOrTheRangeChange) {
  std::vector<Body> bodies = threeShellsAndACloud(1.8, 2.0);
  ShellPairList list(0.05);
  list.update(surfacesOf(bodies), 0.1, "test");
  list.update(surfacesOf(bodies), 0.1, "test");
  EXPECT_EQ(list.builds(), 1);
  list.update(surfacesOf(bodies), 0.11, "test");
  EXPECT_EQ(list.builds(), 2);
  bodies[2].tri.pop_back();
  list.update(surfacesOf(bodies), 0.11, "test");
  EXPECT_EQ(list.builds(), 3);
  bodies[3].x.conservativeResize(3, 59);
  list.update(surfacesOf(bodies), 0.11, "test");
  EXPECT_EQ(list.builds(), 4);
  list.invalidate();
  list.update(surfacesOf(bodies), 0.11, "test");
  EXPECT_EQ(list.builds(), 5);
}

TEST(ShellPairList, RefusesBadInput) {
  EXPECT_THROW(ShellPairList(-1e-3), dpd::InputError);
  EXPECT_THROW(ShellPairList(std::numeric_limits<double>::infinity()), dpd::InputError);
  std::vector<Body> bodies = threeShellsAndACloud(1.8, 2.0);
  ShellPairList list(0.05);
  EXPECT_THROW(list.update(surfacesOf(bodies), 0.0, "test"), dpd::InputError);
  EXPECT_THROW(list.update(surfacesOf(bodies), std::nan(""), "test"), dpd::InputError);
  bodies[1].tri[0][2] = 100000;
  EXPECT_THROW(list.update(surfacesOf(bodies), 0.1, "test"), dpd::InputError);
  bodies = threeShellsAndACloud(1.8, 2.0);
  list.update(surfacesOf(bodies), 0.1, "test");
  bodies[0].x(1, 3) = std::nan("");
  EXPECT_THROW(list.update(surfacesOf(bodies), 0.1, "test"), dpd::InstabilityError);
}
