// Cell list (cellList.h) against brute force: exactly the same set of
// pairs within rc, each pair once, the same minimum-image displacement.
#include "cellList.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

using dpd::CellBox;
using dpd::CellList;
using dpd::Points;
using dpd::Vec3;

namespace {

struct Pair {
  int i, j;
  Vec3 xij;
};

std::vector<Pair> bruteForce(const Points& x, double rc, const CellBox& box) {
  std::vector<Pair> out;
  for (int i = 0; i < x.cols(); ++i)
    for (int j = i + 1; j < x.cols(); ++j) {
      Vec3 d = x.col(i) - x.col(j);
      for (int k = 0; k < 3; ++k)
        if (box.periodic[k]) d[k] -= box.length[k] * std::round(d[k] / box.length[k]);
      if (d.squaredNorm() < rc * rc) out.push_back({i, j, d});
    }
  return out;
}

std::vector<Pair> fromCellList(const CellList& cl) {
  std::vector<Pair> out;
  cl.forEachPair([&](int i, int j, const Vec3& xij, double r2) {
    EXPECT_NEAR(r2, xij.squaredNorm(), 1e-12);
    if (i < j)
      out.push_back({i, j, xij});
    else
      out.push_back({j, i, -xij});
  });
  return out;
}

// Same pairs (no duplicates, none missing) and displacements to 1e-9.
void expectSamePairs(std::vector<Pair> a, std::vector<Pair> b) {
  auto less = [](const Pair& p, const Pair& q) { return std::make_pair(p.i, p.j) < std::make_pair(q.i, q.j); };
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].i, b[k].i);
    ASSERT_EQ(a[k].j, b[k].j);
    EXPECT_LT((a[k].xij - b[k].xij).norm(), 1e-9);
  }
}

Points randomPoints(int n, const Vec3& lo, const Vec3& hi, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Points x(3, n);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) x(d, i) = lo[d] + (hi[d] - lo[d]) * u(gen);
  return x;
}

}  // namespace

TEST(DpdCellList, PeriodicBoxMatchesBruteForce) {
  const Vec3 L(5.3, 6.1, 7.7), lo(-1.0, 0.5, 2.0);
  const CellBox box = CellBox::periodicBox(L, lo);
  // Points also outside the box (they are wrapped), on the faces, and
  // two on top of each other (r = 0 is a pair).
  Points x = randomPoints(1500, lo - L, lo + 2 * L, 1);
  x.col(0) = lo;
  x.col(1) = lo + L;
  x.col(2) = x.col(3);
  CellList cl;
  cl.build(x, 1.0, box);
  EXPECT_EQ(cl.numCells()[0], 5);
  expectSamePairs(bruteForce(x, 1.0, box), fromCellList(cl));
}

TEST(DpdCellList, ThreeCellsPerDirectionAndLargerCutoff) {
  // Exactly 3 cells per direction: the smallest box the half stencil allows.
  // 3 * 1.3 is 3.9000000000000004 > 3.9: take the next double up.
  const double L0 = std::nextafter(3.0 * 1.3, 10.0);
  const CellBox box = CellBox::periodicBox(Vec3(L0, 4.5, 4.2));
  const Points x = randomPoints(400, Vec3::Zero(), Vec3(L0, 4.5, 4.2), 2);
  CellList cl;
  cl.build(x, 1.3, box);
  EXPECT_EQ(cl.numCells()[0], 3);
  EXPECT_EQ(cl.numCells()[1], 3);
  expectSamePairs(bruteForce(x, 1.3, box), fromCellList(cl));
}

TEST(DpdCellList, OpenBoundingBoxMatchesBruteForce) {
  // A moving cloud: the bounding box follows it.
  const CellBox box = CellBox::open();
  CellList cl;
  for (int trial = 0; trial < 3; ++trial) {
    Points x = randomPoints(1200, Vec3(-3, -2, -4), Vec3(4, 3, 2), 10 + trial);
    x.colwise() += Vec3(100.0 * trial, -7.0 * trial, 0.3);
    cl.build(x, 1.0, box);
    expectSamePairs(bruteForce(x, 1.0, box), fromCellList(cl));
  }
  // Degenerate: a flat sheet (one cell thick) and a few far outliers.
  Points x = randomPoints(600, Vec3(0, 0, 0), Vec3(6, 6, 0), 20);
  x.col(0) = Vec3(1e6, 0, 0);
  x.col(1) = Vec3(1e6 + 0.5, 0, 0);
  cl.build(x, 1.0, box);
  EXPECT_LE(cl.numCells()[0] * cl.numCells()[1] * cl.numCells()[2], 8 * 600);
  expectSamePairs(bruteForce(x, 1.0, box), fromCellList(cl));
}

TEST(DpdCellList, CrowdedCellComesInSeveralBatches) {
  // 2500 points in one cell: far more pairs than the pair buffers hold at
  // once (cellList.h, forEachCellHits), so the cell's rows are cut into
  // batches; every pair once, and each row in one piece.
  const CellBox box = CellBox::open();
  CellList cl;
  const Points x = randomPoints(2500, Vec3(0, 0, 0), Vec3(0.5, 0.5, 0.5), 30);
  cl.build(x, 1.0, box);
  expectSamePairs(bruteForce(x, 1.0, box), fromCellList(cl));
  int batches = 0, rows = 0;
  std::vector<int> seen(2500, 0);
  cl.forEachCellHits([&](int numRows, const int* rowEnd, int numPairs, const int* a,
                         const int*, const double*, const double*, const double*,
                         const double*) {
    ++batches;
    EXPECT_EQ(rowEnd[numRows - 1], numPairs);
    for (int r = 0, k = 0; r < numRows; k = rowEnd[r++]) {
      ++rows;
      ++seen[a[k]];
      for (int q = k; q < rowEnd[r]; ++q) EXPECT_EQ(a[q], a[k]);
    }
  });
  EXPECT_GT(batches, 1);
  EXPECT_EQ(rows, 2499);  // every particle but the last has partners after it
  for (int i = 0; i < 2499; ++i) EXPECT_LE(seen[i], 1) << "row " << i << " was split";
}

TEST(DpdCellList, MixedPeriodicAndOpen) {
  CellBox box;
  box.periodic = {{true, false, true}};
  box.length = Vec3(5.0, 0.0, 4.0);
  const Points x = randomPoints(800, Vec3(0, -2, 0), Vec3(5, 3, 4), 30);
  CellList cl;
  cl.build(x, 1.0, box);
  expectSamePairs(bruteForce(x, 1.0, box), fromCellList(cl));
}

TEST(DpdCellList, RebuildReusesBuffers) {
  const CellBox box = CellBox::periodicBox(Vec3(8, 8, 8));
  Points x = randomPoints(1536, Vec3::Zero(), Vec3(8, 8, 8), 40);
  CellList cl;
  cl.build(x, 1.0, box);
  const int* ord = cl.order().data();
  const double* xs = cl.xs().data();
  for (int k = 0; k < 5; ++k) {
    x = randomPoints(1536, Vec3::Zero(), Vec3(8, 8, 8), 41 + k);
    cl.build(x, 1.0, box);
    EXPECT_EQ(ord, cl.order().data());
    EXPECT_EQ(xs, cl.xs().data());
  }
  expectSamePairs(bruteForce(x, 1.0, box), fromCellList(cl));
  // Open box moving with the points: same buffers while N is the same.
  CellList open;
  open.build(x, 1.0, CellBox::open());
  const int* ordOpen = open.order().data();
  for (int k = 0; k < 3; ++k) {
    x.colwise() += Vec3(0.37, -0.1, 0.05);
    open.build(x, 1.0, CellBox::open());
    EXPECT_EQ(ordOpen, open.order().data());
  }
  expectSamePairs(bruteForce(x, 1.0, CellBox::open()), fromCellList(open));
}

TEST(DpdCellList, RefusesTooSmallPeriodicBoxAndBadCutoff) {
  const Points x = randomPoints(10, Vec3::Zero(), Vec3(2, 2, 2), 50);
  CellList cl;
  EXPECT_THROW(cl.build(x, 1.0, CellBox::periodicBox(Vec3(2.9, 5, 5))), dpd::InputError);
  EXPECT_THROW(cl.build(x, 0.0, CellBox::open()), dpd::InputError);
  Points bad = x;
  bad(1, 3) = std::nan("");
  EXPECT_THROW(cl.build(bad, 1.0, CellBox::open()), dpd::InstabilityError);
}
