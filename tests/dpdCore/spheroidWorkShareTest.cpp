// The core's pair work shared among ranks (workShare.h, slabPartition.h,
// SpheroidModel::setWorkShare): ranks are threads here, with the all-gather
// of threadAllGather.h; a run on 2 or 3 ranks must be bitwise the serial
// run on every rank.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <thread>

#include "parameterPresets.h"
#include "sphereMesh.h"
#include "spheroidModel.h"
#include "threadAllGather.h"

namespace dpd {
namespace {

// The paper's material at 120 um, 362 vertices, ~440 core particles
// (a thin skin, so that the pair list and the slabs are rebuilt often)
struct SharedSpheroid {
  TriMesh mesh;
  ModelParameters params;
  SpheroidModelOptions options;
  SharedSpheroid() {
    SpheroidParameters in = paperTable1();
    in.diameter = 120e-6;
    in.numVertices = 362;
    in.d0Model = 120.0;
    mesh = makeSphere(362, 60.0);
    params = deriveModelParameters(in, referenceShape(mesh));
    options.neighbourSkin = 0.01 * params.coreCutoff;
  }
};

void expectBitwise(const SpheroidModel& a, const SpheroidModel& b) {
  EXPECT_EQ((a.positions() - b.positions()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.velocities() - b.velocities()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((a.forces() - b.forces()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(a.energies().corePairs, b.energies().corePairs);
}

// numRanks models stepped together in threads, each holding the whole
// spheroid and computing its slab's pair forces
void runShared(const SharedSpheroid& s, int numRanks, long steps,
               std::vector<std::unique_ptr<SpheroidModel>>& ranks) {
  ThreadAllGather gather(numRanks);
  for (int r = 0; r < numRanks; ++r) {
    ranks.push_back(std::make_unique<SpheroidModel>(s.params, s.mesh, s.options));
    ranks.back()->setWorkShare(gather.share(r));
  }
  std::vector<std::thread> threads;
  for (int r = 0; r < numRanks; ++r)
    threads.emplace_back([&ranks, r, steps] { ranks[r]->advance(steps); });
  for (auto& t : threads) t.join();
}

TEST(SpheroidWorkShare, TwoAndThreeRanksAreBitwiseTheSerialRun) {
  SharedSpheroid s;
  const long steps = 1000;
  SpheroidModel serial(s.params, s.mesh, s.options);
  ASSERT_GT(serial.numCore(), 300);
  serial.advance(steps);
  ASSERT_GT(serial.pairList().numBuilds(), 20);  // the slabs were cut again
  for (int numRanks : {2, 3}) {
    std::vector<std::unique_ptr<SpheroidModel>> ranks;
    runShared(s, numRanks, steps, ranks);
    for (int r = 0; r < numRanks; ++r) {
      SCOPED_TRACE("rank " + std::to_string(r) + " of " + std::to_string(numRanks));
      expectBitwise(*ranks[r], serial);
    }
  }
}

TEST(SpheroidWorkShare, SlabsSplitTheParticlesEvenlyAlongX) {
  SharedSpheroid s;
  SpheroidModel model(s.params, s.mesh);
  const int n = model.numShell() + model.numCore();
  WorkShare share;
  share.numRanks = 3;
  SlabPartition slabs;
  slabs.assign(model.positions(), n, share);
  std::vector<int> seen(n, 0);
  double lastMax = -1e300;
  for (int r = 0; r < 3; ++r) {
    EXPECT_EQ(slabs.numMembers(r), share.blockBegin(n, r + 1) - share.blockBegin(n, r));
    double lo = 1e300, hi = -1e300;
    for (int q = 0; q < slabs.numMembers(r); ++q) {
      const int i = slabs.members(r)[q];
      if (q > 0) EXPECT_LT(slabs.members(r)[q - 1], i);
      EXPECT_EQ(slabs.owner(i), r);
      ++seen[i];
      lo = std::min(lo, model.positions()(0, i));
      hi = std::max(hi, model.positions()(0, i));
    }
    EXPECT_LE(lastMax, lo) << "slab " << r << " starts before the previous one ends";
    lastMax = hi;
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), n);
}

TEST(SpheroidWorkShare, ColumnBlocksReachEveryRank) {
  const int numRanks = 3, n = 10;
  ThreadAllGather gather(numRanks);
  std::vector<Points> a(numRanks, Points::Zero(3, n + 2));
  std::vector<std::thread> threads;
  for (int r = 0; r < numRanks; ++r) {
    threads.emplace_back([&, r] {
      const WorkShare share = gather.share(r);
      for (int i = share.blockBegin(n); i < share.blockEnd(n); ++i)
        a[r].col(i) = Vec3(i, 10 * i, 100 * i);
      ColumnBlockGather columns;
      columns(share, a[r], n);
    });
  }
  for (auto& t : threads) t.join();
  for (int r = 0; r < numRanks; ++r) {
    for (int i = 0; i < n; ++i) EXPECT_EQ(a[r].col(i), Vec3(i, 10 * i, 100 * i)) << r << " " << i;
    EXPECT_EQ(a[r].col(n).norm() + a[r].col(n + 1).norm(), 0.0);  // past n: untouched
  }
}

TEST(SpheroidWorkShare, RefusesAShareWithoutAnAllGatherOrAValidRank) {
  SharedSpheroid s;
  SpheroidModel model(s.params, s.mesh);
  WorkShare noGather;
  noGather.numRanks = 2;
  EXPECT_THROW(model.setWorkShare(noGather), InputError);
  ThreadAllGather gather(2);
  WorkShare badRank = gather.share(2);
  EXPECT_THROW(model.setWorkShare(badRank), InputError);
}

}  // namespace
}  // namespace dpd
