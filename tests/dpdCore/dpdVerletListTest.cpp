// Verlet list with a skin (verletList.h): exactly the pairs within rc + skin
// in canonical order, the skin/2 rebuild criterion, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

#include "counterRng.h"
#include "verletList.h"

namespace dpd {
namespace {

Points randomCloud(int n, double size, std::uint64_t seed) {
  const CounterRng rng(seed, 0, 99);
  Points x(3, n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) x(d, i) = size * rng.uniform(i, d);
  return x;
}

std::vector<std::pair<int, int>> bruteForce(const Points& x, double cut, int numExcluded) {
  std::vector<std::pair<int, int>> p;
  for (int i = 0; i < x.cols(); ++i)
    for (int j = i + 1; j < x.cols(); ++j)
      if (!(i < numExcluded && j < numExcluded) && (x.col(i) - x.col(j)).squaredNorm() < cut * cut)
        p.emplace_back(i, j);
  return p;  // already in canonical order (i, then j ascending)
}

std::vector<std::pair<int, int>> listed(const VerletList& l) {
  std::vector<std::pair<int, int>> p;
  for (int i = 0; i < l.size(); ++i)
    for (int k = l.rowBegin(i); k < l.rowEnd(i); ++k) p.emplace_back(i, l.neighbour(k));
  return p;
}

TEST(DpdVerletList, HoldsExactlyThePairsWithinCutoffPlusSkinInCanonicalOrder) {
  // 600 points in a 6^3 box (density ~2.8), rc = 1, skin 0.3, the first
  // 100 points excluded among themselves; compared with all N^2/2 pairs.
  const Points x = randomCloud(600, 6.0, 1);
  VerletList l;
  l.build(x, 1.0, 0.3, 100);
  const auto expected = bruteForce(x, 1.3, 100);
  ASSERT_GT(expected.size(), 1000u);
  EXPECT_EQ(listed(l), expected);  // same pairs, same order
  EXPECT_EQ(l.numPairs(), static_cast<int>(expected.size()));
  EXPECT_EQ(l.numBuilds(), 1);
  EXPECT_DOUBLE_EQ(l.listCutoff(), 1.3);
  int longest = 0;
  for (int i = 0; i < l.size(); ++i) longest = std::max(longest, l.rowEnd(i) - l.rowBegin(i));
  EXPECT_EQ(l.maxRowLength(), longest);
}

TEST(DpdVerletList, RebuildOnlyPastHalfTheSkinAndNeverMissesAPairWithinCutoff) {
  const double rc = 1.0, skin = 0.4;
  Points x = randomCloud(500, 6.0, 2);
  VerletList l;
  EXPECT_TRUE(l.needsRebuild(x));  // never built
  l.build(x, rc, skin);
  EXPECT_FALSE(l.needsRebuild(x));
  // Move every point by a random displacement of length just below skin/2:
  // no rebuild is asked for, and every pair now within rc is listed.
  const CounterRng rng(3, 0, 99);
  Points y = x;
  for (int i = 0; i < x.cols(); ++i) {
    Vec3 d(rng.uniformUnit(i, 0), rng.uniformUnit(i, 1), rng.uniformUnit(i, 2));
    y.col(i) += 0.999 * 0.5 * skin * d.normalized();
  }
  EXPECT_FALSE(l.needsRebuild(y));
  const auto inList = listed(l);
  for (const auto& p : bruteForce(y, rc, 0))
    EXPECT_TRUE(std::binary_search(inList.begin(), inList.end(), p))
        << "pair " << p.first << "-" << p.second << " within rc is not listed";
  // One point a little past skin/2: rebuild.
  y.col(7) = x.col(7) + Vec3(0.0, 0.0, 0.501 * skin);
  EXPECT_TRUE(l.needsRebuild(y));
  // A NaN position: rebuild (whose cell list then throws).
  Points z = x;
  z(1, 3) = std::nan("");
  EXPECT_TRUE(l.needsRebuild(z));
  EXPECT_THROW(l.build(z, rc, skin), InstabilityError);
  // Another number of particles: rebuild.
  EXPECT_TRUE(l.needsRebuild(x.leftCols(400)));
}

TEST(DpdVerletList, ZeroSkinRebuildsOnAnyMove) {
  Points x = randomCloud(50, 3.0, 4);
  VerletList l;
  l.build(x, 1.0, 0.0);
  EXPECT_FALSE(l.needsRebuild(x));
  x(0, 10) += 1e-12;
  EXPECT_TRUE(l.needsRebuild(x));
}

TEST(DpdVerletList, RefusesBadCutoffOrSkin) {
  const Points x = randomCloud(10, 2.0, 5);
  VerletList l;
  EXPECT_THROW(l.build(x, 0.0, 0.1), InputError);
  EXPECT_THROW(l.build(x, 1.0, -0.1), InputError);
  EXPECT_THROW(l.build(x, 1.0, std::nan("")), InputError);
}

}  // namespace
}  // namespace dpd
