// The catalogue's bounds and the compression model's effect terms.
#include <gtest/gtest.h>

#include <cmath>

#include "compressionModel.h"
#include "effects.h"

using namespace modelGap;

TEST(modelGapEffects, CatalogueHasTheIssuesEffects) {
  const auto c = defaultCatalogue();
  for (const char* n : {"membraneViscosity", "bendingRigidity", "coreCompressibility", "prestress",
                        "wallFriction", "adhesion", "interiorViscosity", "fluidForces"}) {
    bool found = false;
    for (const Effect& e : c) found = found || e.name == n;
    EXPECT_TRUE(found) << n;
  }
  for (const Effect& e : c) EXPECT_FALSE(e.signature.empty()) << e.name;
}

TEST(modelGapEffects, BoundsThatExcludeTheDefaultAreRefused) {
  Effect e = makeEffect("adhesion", "adhesion");
  FreeParameter p = e.parameters[0];
  p.lower = 10;  // the default 0 (effect off) is outside
  try {
    p.validate();
    FAIL() << "no error";
  } catch (const std::invalid_argument& err) {
    EXPECT_NE(std::string(err.what()).find("exclude its default"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("adhesion.stress"), std::string::npos) << err.what();
  }
  EXPECT_THROW(makeEffect("magic", "x"), std::invalid_argument);
  EXPECT_THROW(makeCalibration("colour"), std::invalid_argument);
}

TEST(modelGapEffects, UnitCoordinatesRoundTrip) {
  for (const Effect& e : defaultCatalogue())
    for (const FreeParameter& p : e.parameters)
      for (double u : {0.0, 0.3, 1.0}) EXPECT_NEAR(p.toUnit(p.fromUnit(u)), u, 1e-12) << p.name;
}

// Only an upper bound the fit lies on is widened, and never one that is
// the model's own value (kvFactor 1) or a calibration parameter's
TEST(modelGapEffects, UpperBoundOnWhichTheFitLiesIsDoubled) {
  std::vector<FreeParameter> ps = {makeCalibration("shearModulus"),
                                   makeEffect("membraneViscosity", "mv").parameters[0],
                                   makeEffect("coreCompressibility", "cc").parameters[0]};
  const double mvUpper = ps[1].upper, calUpper = ps[0].upper;
  std::vector<double> inside = {calUpper, 0.5 * mvUpper, ps[2].upper};
  EXPECT_TRUE(widenUpperBoundsAt(ps, 1, inside).empty());
  EXPECT_EQ(ps[1].upper, mvUpper);
  std::vector<double> on = {calUpper, mvUpper, ps[2].upper};
  const std::vector<std::string> w = widenUpperBoundsAt(ps, 1, on);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("mv.factor"), std::string::npos) << w[0];
  EXPECT_EQ(ps[1].upper, 2 * mvUpper);
  EXPECT_EQ(ps[0].upper, calUpper);  // before `first`: not an effect's
  EXPECT_EQ(ps[2].upper, 1.0);       // the model's own kv
  EXPECT_NEAR(ps[1].toUnit(mvUpper), std::log(mvUpper / ps[1].lower) / std::log(2 * mvUpper / ps[1].lower),
              1e-12);
}

TEST(modelGapEffects, ScheduleAndSmallRun) {
  LoadSchedule s;
  EXPECT_EQ(s.factor(0.0), 0.0);
  EXPECT_NEAR(s.factor(0.5 * (s.loadStart + s.loadEnd)), 0.5, 1e-12);
  EXPECT_EQ(s.factor(0.5 * (s.loadEnd + s.releaseStart)), 1.0);
  EXPECT_EQ(s.factor(s.endTime), 0.0);
  LoadSchedule bad = s;
  bad.releaseStart = bad.loadStart;
  EXPECT_THROW(bad.validate(), std::invalid_argument);

  // A 42-vertex shell for 60 ms: the compression flattens the outline
  // (X seen vertical shrinks); a prestress of 1e-6 N/m (0.16 mu0) stiffens
  // the shell (the strain at 30 ms drops; doc/notes.md) and shrinks it
  // a little (kv dV/V = 2 T0/R: 6e-5 of the volume).
  CompressionSetup c;
  c.physical.diameter = 80e-6;
  c.physical.d0Model = 80;
  c.physical.numVertices = 42;
  c.physical.hasCore = false;
  c.schedule = {0.01, 0.02, 0.04, 0.05, 0.06};
  c.sampleInterval = 0.005;
  const Series plain = simulateCompression(c, ModelVariant{});
  const int lx = plain.find("lengthX");
  ASSERT_GE(lx, 0);
  const size_t hold = static_cast<size_t>(0.035 / 0.005);
  EXPECT_LT(plain.values[lx][hold], 0.97 * plain.values[lx][0]);
  EXPECT_NEAR(plain.values[plain.find("strain")][0], 0.0, 1e-12);
  ModelVariant pre;
  pre.surfaceTension = 1e-6;
  const Series tense = simulateCompression(c, pre);
  const size_t before = static_cast<size_t>(0.01 / 0.005), peak = static_cast<size_t>(0.03 / 0.005);
  const int v = plain.find("volume"), e = plain.find("strain");
  EXPECT_LT(tense.values[v][before], plain.values[v][before] * (1 - 3e-5));
  EXPECT_LT(tense.values[e][peak], 0.97 * plain.values[e][peak]);
}
