// The spheroid's core pair list (verletList.h inside SpheroidModel): the
// trajectory is bitwise the same for any skin, i.e. whether the list is
// rebuilt every step (skin 0) or rarely, and a restart with another skin
// continues identically.
#include <gtest/gtest.h>

#include "parameterPresets.h"
#include "sphereMesh.h"
#include "spheroidModel.h"

namespace dpd {
namespace {

struct SmallSpheroid {  // as in spheroidModelTest.cpp: 80 um, 162 vertices
  TriMesh mesh;
  ModelParameters params;
  SmallSpheroid() {
    SpheroidParameters in = paperTable1();
    in.diameter = 80e-6;
    in.numVertices = 162;
    in.d0Model = 80.0;
    mesh = makeSphere(162, 40.0);
    params = deriveModelParameters(in, referenceShape(mesh));
  }
};

SpheroidModelOptions withSkin(double skin) {
  SpheroidModelOptions o;
  o.neighbourSkin = skin;
  return o;
}

TEST(SpheroidPairList, TrajectoryIsBitwiseTheSameForAnySkin) {
  SmallSpheroid s;
  SpheroidModel every(s.params, s.mesh, withSkin(0.0));
  SpheroidModel rare(s.params, s.mesh);  // default skin rc / 10
  SpheroidModel wide(s.params, s.mesh, withSkin(0.5 * s.params.coreCutoff));
  ASSERT_GT(every.numCore(), 50);
  for (int k = 0; k < 4; ++k) {
    every.advance(50);
    rare.advance(50);
    wide.advance(50);
    EXPECT_EQ((every.positions() - rare.positions()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((every.velocities() - rare.velocities()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((every.positions() - wide.positions()).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(every.energies().corePairs, wide.energies().corePairs);
  }
  // skin 0 rebuilt at every force evaluation, the others far less often
  EXPECT_GE(every.pairList().numBuilds(), 200);
  EXPECT_LT(rare.pairList().numBuilds(), 100);
  EXPECT_LT(wide.pairList().numBuilds(), rare.pairList().numBuilds() + 1);
  EXPECT_GT(wide.pairList().numPairs(), rare.pairList().numPairs());
}

TEST(SpheroidPairList, RestartWithAnotherSkinContinuesBitwise) {
  SmallSpheroid s;
  SpheroidModel whole(s.params, s.mesh), first(s.params, s.mesh);
  whole.advance(200);
  first.advance(100);
  SpheroidModel second(s.params, s.mesh, withSkin(0.3 * s.params.coreCutoff));
  second.setState(first.positions(), first.velocities(), first.forces(), first.stepCount());
  second.advance(100);
  EXPECT_EQ((second.positions() - whole.positions()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((second.velocities() - whole.velocities()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SpheroidPairList, RefusesANonFiniteSkin) {
  SmallSpheroid s;
  EXPECT_THROW(SpheroidModel(s.params, s.mesh, withSkin(std::nan(""))), InputError);
}

}  // namespace
}  // namespace dpd
