// The separating measurement (experimentDesign.h): the alternatives change
// one thing each, the separation is the chi2 of one series against the
// other as noise-free data (offset refitted), and it is zero for equal
// predictions.
#include <gtest/gtest.h>

#include <cmath>

#include "experimentDesign.h"
#include "relaxationModel.h"
#include "synthetic.h"

using namespace modelGap;
using namespace modelGapTest;

TEST(modelGapExperimentDesign, AlternativesChangeOneThingEach) {
  const CompressionSetup m = smallShellSetup(162, 1);
  const std::vector<Experiment> e = alternativeExperiments(m);
  ASSERT_GE(e.size(), 6u);
  EXPECT_EQ(e[0].name, "asMeasured");
  const Experiment f = experimentByName(m, "forceDouble");
  EXPECT_DOUBLE_EQ(f.setup.force, 2 * m.force);
  const Experiment h = experimentByName(m, "longHold");
  const double hold = m.schedule.releaseStart - m.schedule.loadEnd;
  EXPECT_NEAR(h.setup.schedule.releaseStart - h.setup.schedule.loadEnd, 3 * hold, 1e-12);
  EXPECT_NEAR(h.setup.schedule.releaseEnd - h.setup.schedule.releaseStart,
              m.schedule.releaseEnd - m.schedule.releaseStart, 1e-12);
  EXPECT_NEAR(h.setup.schedule.endTime - h.setup.schedule.releaseEnd, m.schedule.endTime - m.schedule.releaseEnd,
              1e-12);
  const Experiment r = experimentByName(m, "fastRamp");
  EXPECT_NEAR(r.setup.schedule.loadEnd - r.setup.schedule.loadStart,
              (m.schedule.loadEnd - m.schedule.loadStart) / 3, 1e-12);
  const Experiment z = experimentByName(m, "cameraAlongZ");
  EXPECT_NEAR(z.setup.camera.direction().dot(dpd::Vec3::UnitZ()), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(z.setup.force, m.force);
  EXPECT_THROW(experimentByName(m, "forceTriple"), std::invalid_argument);
  try {
    experimentByName(m, "forceTriple");
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("longHold"), std::string::npos) << "lists the names";
  }
}

// Two relaxations of amplitudes 1 and 1.1 sampled every 2 ms with noise
// 0.02: the separation is sum ((y_a - y_b) / sigma)^2 over the frames (the
// offset cannot help: the onsets coincide), symmetric, and zero for a = b
TEST(modelGapExperimentDesign, SeparationIsTheChiSquareBetweenPredictions) {
  const Series a = relaxation(1.0, 0.02), b = relaxation(1.1, 0.02);
  const double d = separation(a, b, {"strain"}, {0.02}, 2e-3, 0.0);
  double expected = 0;
  for (double t = 0; t <= 0.4 + 1e-12; t += 2e-3) {
    const double g = t < 0.05 ? 0.0 : 1 - std::exp(-(t - 0.05) / 0.02);
    expected += std::pow(0.1 * g / 0.02, 2);
  }
  EXPECT_NEAR(d, expected, 1e-6 * expected);
  EXPECT_NEAR(separation(b, a, {"strain"}, {0.02}, 2e-3, 0.0), expected, 1e-6 * expected);
  EXPECT_NEAR(separation(a, a, {"strain"}, {0.02}, 2e-3, 0.01), 0.0, 1e-12);
  // a shift in time is absorbed by the clock offset
  Series shifted = a;
  for (double& t : shifted.time) t += 4e-3;
  EXPECT_LT(separation(a, shifted, {"strain"}, {0.02}, 2e-3, 0.01), 1e-3 * expected);
  EXPECT_THROW(separation(a, b, {"volume"}, {0.02}, 2e-3, 0.0), std::invalid_argument);
}
