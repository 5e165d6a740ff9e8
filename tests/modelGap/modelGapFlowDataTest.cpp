// Flow-run output as measured data (the paper's situation of
// tutorials/modelGap/paper): spheroidFoam's spheroid.dat read with the
// workflow's column names, degraded with the stated noise and clock offset,
// written and read back in SI; the passage's phases from the position.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "gapAnalysis.h"
#include "spheroidDat.h"
#include "synthetic.h"

using namespace modelGap;

namespace {

// A spheroid.dat of n rows: the centroid moves at 1 mm/s along Z, the mean
// strain is a bump, segment 3 is twice it, the projected area constant.
// One file per n: CTest runs these tests as separate processes, at once.
std::string writeSpheroidDat(int n) {
  const std::string f = std::string(MODELGAP_TEST_DIR) + "/flow-spheroid-" + std::to_string(n) + ".dat";
  std::ofstream out(f);
  out << "# spheroid.dat: test\n# column 1: time [s]\n# column 2: centroidZ [m]\n"
      << "# column 3: meanStrain [-]  (mean of the segment strains)\n"
      << "# column 4: projectedArea [m^2]\n# column 5: strain3 [-]  (segment from point 3 to 4)\n";
  for (int i = 0; i < n; ++i) {
    const double t = 0.01 * i, e = 0.2 * std::exp(-std::pow((t - 0.5 * 0.01 * n) / 0.5, 2));
    out << t << " " << 1e-3 * t << " " << e << " " << 6.4e-8 << " " << 2 * e << "\n";
  }
  return f;
}

}  // namespace

TEST(modelGapFlowData, ReadsSpheroidDatWithTheWorkflowsNames) {
  const Series s = readSpheroidDat(writeSpheroidDat(50));
  ASSERT_EQ(s.time.size(), 50u);
  EXPECT_GE(s.find("strain"), 0);          // meanStrain
  EXPECT_GE(s.find("segmentStrain3"), 0);  // strain3
  EXPECT_GE(s.find("centroidZ"), 0);
  EXPECT_LT(s.find("meanStrain"), 0);
  EXPECT_DOUBLE_EQ(s.values[s.find("segmentStrain3")][25], 2 * s.values[s.find("strain")][25]);
}

TEST(modelGapFlowData, DegradedDataCarryTheStatedNoiseAndOffset) {
  const int n = 4000;
  const Series s = readSpheroidDat(writeSpheroidDat(n));
  SyntheticOptions o;
  o.noiseFraction = 0.02;
  o.clockOffset = 0.1;
  o.positionNoise = 2e-6;
  o.columns = {"strain", "segmentStrain3", "projectedArea", "centroidZ"};
  std::vector<double> sigma;
  const DataTable t = syntheticDataFrom(s, 10, o, &sigma);
  const std::string f = std::string(MODELGAP_TEST_DIR) + "/flow-measured-" + std::to_string(n) + ".dat";
  writeDataTable(f, t, "test");
  const DataTable r = readDataTable(f);  // units as written (um, um2), back in SI
  ASSERT_EQ(r.numRows(), n);
  ASSERT_EQ(sigma.size(), 4u);
  EXPECT_NEAR(r.time()[0], 0.1, 1e-12);
  EXPECT_NEAR(r.time()[n - 1] - r.time()[0], s.time.back(), 1e-9);
  const double strainRange = 0.2;  // the bump's height (to 1e-9 at the ends)
  EXPECT_NEAR(sigma[0], 0.02 * strainRange, 1e-9);
  EXPECT_NEAR(sigma[1], 0.02 * strainRange, 1e-9);  // segments: the mean strain's range
  EXPECT_DOUBLE_EQ(sigma[3], 2e-6);                  // the position: the stated noise
  const char* names[] = {"strain", "segmentStrain3", "projectedArea", "centroidZ"};
  for (int c = 0; c < 4; ++c) {
    const std::vector<double>& x = r.column(names[c]);
    const std::vector<double>& y = s.values[s.find(names[c])];
    double ss = 0, mean = 0;
    for (int i = 0; i < n; ++i) mean += (x[i] - y[i]) / n, ss += std::pow(x[i] - y[i], 2) / n;
    const double sd = std::sqrt(ss - mean * mean);
    if (sigma[c] == 0) {
      EXPECT_NEAR(sd, 0, 1e-6 * std::abs(y[0])) << names[c];
    } else {
      EXPECT_NEAR(sd / sigma[c], 1, 0.05) << names[c];  // 4000 samples: 1.1 % standard error
      EXPECT_NEAR(mean / sigma[c], 0, 0.06) << names[c];
    }
  }
}

TEST(modelGapFlowData, PhasesFromTheNoisyCentroid) {
  const Series s = readSpheroidDat(writeSpheroidDat(300));  // z = 1 mm/s x t, to 2.99 mm
  SyntheticOptions o;
  o.clockOffset = 0.1;
  o.positionNoise = 2e-6;
  o.columns = {"centroidZ"};
  const DataTable t = syntheticDataFrom(s, 10, o);
  const std::vector<Phase> p = phasesFromPosition(t.time(), t.column("centroidZ"),
                                                  {0.5e-3, 1.5e-3, 2.5e-3},
                                                  {"approach", "entry", "inside", "exit"});
  ASSERT_EQ(p.size(), 4u);
  // z reaches 0.5 mm at 0.5 s of the run, 0.6 s of the data clock; 2 um of
  // noise moves the crossing by at most one 10 ms frame
  EXPECT_NEAR(p[1].start, 0.6, 0.0101);
  EXPECT_NEAR(p[2].start, 1.6, 0.0101);
  EXPECT_NEAR(p[3].start, 2.6, 0.0101);
  EXPECT_EQ(p[3].name, "exit");
}

namespace {
// A spheroid.dat as spheroidImageStrain writes it: centroidY (along the
// viewing direction) and volume nan in every row; with badRow >= 0 the
// strain is nan in that row only
std::string writeImageSpheroidDat(const std::string& name, int badRow) {
  const std::string f = std::string(MODELGAP_TEST_DIR) + "/" + name;
  std::ofstream out(f);
  out << "# spheroid.dat: camera frames\n# column 1: time [s]\n# column 2: centroidY [m]  (nan)\n"
      << "# column 3: centroidZ [m]\n# column 4: volume [m^3]  (nan)\n"
      << "# column 5: meanStrain [-]\n# column 6: perimeter [m]\n# column 7: strain0 [-]\n";
  for (int i = 0; i < 6; ++i)
    out << 0.01 * i << " nan " << 1e-6 * i << " nan " << (i == badRow ? "nan" : std::to_string(0.01 * i))
        << " 2.5e-4 " << 0.02 * i << "\n";
  return f;
}
}  // namespace

TEST(modelGapFlowData, ImageSpheroidDatLeavesOutTheUnmeasuredColumns) {
  const std::string f = writeImageSpheroidDat("image-spheroid.dat", -1);
  ASSERT_TRUE(isSpheroidDat(f));
  const DataTable t = readMeasuredData(f);
  ASSERT_EQ(t.numRows(), 6);
  EXPECT_TRUE(t.has("strain"));
  EXPECT_TRUE(t.has("segmentStrain0"));
  EXPECT_TRUE(t.has("centroidZ"));
  EXPECT_FALSE(t.has("centroidY"));   // nan throughout: not measured
  EXPECT_FALSE(t.has("volume"));
  EXPECT_FALSE(t.has("perimeter"));   // not a workflow column
  EXPECT_DOUBLE_EQ(t.column("segmentStrain0")[5], 0.1);
  EXPECT_DOUBLE_EQ(t.column("centroidZ")[3], 3e-6);  // SI as written
}

TEST(modelGapFlowData, ImageSpheroidDatWithANanAmongMeasuredValuesIsAnError) {
  const std::string f = writeImageSpheroidDat("image-spheroid-bad.dat", 3);
  try {
    readMeasuredData(f);
    FAIL() << "a nan in a measured column was accepted";
  } catch (const DataError& e) {
    EXPECT_NE(std::string(e.what()).find("'strain'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("row 4"), std::string::npos) << e.what();
  }
}

TEST(modelGapFlowData, ATableWithAUnitHeaderIsNotASpheroidDat) {
  const std::string f = std::string(MODELGAP_TEST_DIR) + "/table-not-spheroid.dat";
  std::ofstream(f) << "# measured\ntime[ms] strain[%]\n0 0\n1 0.5\n2 1\n3 1.5\n4 2\n";
  EXPECT_FALSE(isSpheroidDat(f));
  const DataTable t = readMeasuredData(f);
  EXPECT_DOUBLE_EQ(t.column("strain")[1], 0.005);
}
