// Red blood cell optical-tweezers stretching: the Evans-Fung cell with the
// standard RBC parameters (healthyRbcFedosov2010: mu0 = 6.3 uN/m,
// kc = 2.4e-19 J, Nv = 500, no core) against Mills et al. 2004 (Mech. Chem.
// Biosyst. 1:169), reference-data/mills2004-rbc-stretching.dat, following
// Fedosov, Caswell & Karniadakis 2010 (Biophys. J. 98:2215).
//
// Protocol (rbcStretching.h): stretch in the disc plane along x, D_T along
// y; total force F on each of two fixed patches of 2 % of the vertices
// (10 of 500) at the ends, i.e. a contact area 0.02 x 133 um^2 = 2.7 um^2 =
// a disc of 1.9 um diameter: the ~2 um bead contact diameter assumed by
// the models of this experiment (5 % would be 2.9 um). The forces of the data
// file are applied in increasing order, each continuing from the previous
// state: 2000 steps to relax, then 2000 steps averaged (40 samples).
// Spontaneous angles: one per hinge from the Evans-Fung mesh
// (SpontaneousAngle::ReferenceShape, the default of RbcStretchingOptions),
// so that the reference cell is stress-free in bending as it is for the
// springs; with Fedosov's theta0(Nv) of a sphere D_T lies above the band
// at several forces (validation/rbcStretching/README.md).
//
// Speed-up, not a change of the model: the steady shapes are Boltzmann
// averages of the energy and do not depend on the membrane viscosity
// (rbcStretching.h), only the time to reach them does. The test uses
// eta_m^M = 12.5 instead of the preset's 100: the automatic time step is 8
// times larger (0.0054, now limited by the elastic terms), the viscous time
// t_m = eta_m D0 / Y 8 times shorter (46 steps), and 2000 steps are ~40 t_m.
// The diameters agree with those of the preset-viscosity run of
// 10000 + 10000 steps per force (validation/rbcStretching/README.md).
// Cost: 13 x 4000 steps of a 500-vertex shell, paid by each of the two
// sweep tests.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "evansFung.h"
#include "parameterPresets.h"
#include "rbcStretching.h"

namespace dpd {
namespace {

const std::string kMillsFile =
    std::string(SPHEROIDFOAM_REFERENCE_DATA) + "/mills2004-rbc-stretching.dat";

struct RbcCase {
  TriMesh mesh;
  ModelParameters params;
  explicit RbcCase(double membraneViscosityModel = -1) {
    SpheroidParameters in = healthyRbcFedosov2010();
    if (membraneViscosityModel > 0) in.membraneViscosityModel = membraneViscosityModel;
    mesh = makeEvansFung(in.numVertices, in.d0Model);
    params = deriveModelParameters(in, referenceShape(mesh));
  }
};

class RbcStretchingSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    rows_ = new std::vector<MillsStretchingRow>(readMillsStretchingData(kMillsFile));
    RbcCase c(12.5);  // see the header: faster to the same steady state
    um_ = c.params.units.lengthToSI(1.0) * 1e6;
    RbcStretchingOptions o;
    o.contactFraction = 0.02;
    EXPECT_EQ(o.model.spontaneousAngle, SpontaneousAngle::ReferenceShape);
    o.relaxSteps = 2000;
    o.averageSteps = 2000;
    o.sampleEvery = 50;
    std::vector<double> forces;
    for (const MillsStretchingRow& r : *rows_)
      forces.push_back(c.params.units.forceToModel(r.forcePN * 1e-12));
    sim_ = new std::vector<RbcStretchingPoint>(runRbcStretching(c.params, c.mesh, forces, o));
  }
  static void TearDownTestSuite() {
    delete rows_;
    delete sim_;
    rows_ = nullptr;
    sim_ = nullptr;
  }
  static std::vector<MillsStretchingRow>* rows_;
  static std::vector<RbcStretchingPoint>* sim_;
  static double um_;  // one model length in um
};

std::vector<MillsStretchingRow>* RbcStretchingSweep::rows_ = nullptr;
std::vector<RbcStretchingPoint>* RbcStretchingSweep::sim_ = nullptr;
double RbcStretchingSweep::um_ = 0.0;

// ctest runs every test in its own process (gtest_discover_tests), so each
// TEST_F of this fixture pays for the whole sweep: two of them only.

TEST_F(RbcStretchingSweep, AxialDiameterInsideMillsBandAreaAndVolumeHeld) {
  ASSERT_EQ(sim_->size(), rows_->size());
  for (std::size_t k = 0; k < rows_->size(); ++k) {
    const MillsStretchingRow& r = (*rows_)[k];
    const RbcStretchingPoint& p = (*sim_)[k];
    const double da = p.axial * um_;
    EXPECT_GE(da, r.axialLow) << "F = " << r.forcePN << " pN";
    EXPECT_LE(da, r.axialHigh) << "F = " << r.forcePN << " pN";
    // D_A grows with every step of the force list.
    if (k > 0) EXPECT_GT(p.axial, (*sim_)[k - 1].axial) << "F = " << r.forcePN << " pN";
    // ka = 49 mu0 and kv hold the total area and the volume within 1 %
    // (Fedosov et al.) up to the largest force.
    EXPECT_NEAR(p.areaRatio, 1.0, 0.01) << "F = " << r.forcePN << " pN";
    EXPECT_NEAR(p.volumeRatio, 1.0, 0.01) << "F = " << r.forcePN << " pN";
  }
}

TEST_F(RbcStretchingSweep, TransverseDiameterInsideMillsBand) {
  ASSERT_EQ(sim_->size(), rows_->size());
  for (std::size_t k = 0; k < rows_->size(); ++k) {
    const MillsStretchingRow& r = (*rows_)[k];
    const double dt = (*sim_)[k].transverse * um_;
    EXPECT_GE(dt, r.transverseLow) << "F = " << r.forcePN << " pN";
    EXPECT_LE(dt, r.transverseHigh) << "F = " << r.forcePN << " pN";
  }
  // The cell narrows as it is pulled: D_T falls by > 30 % from 0 to 193 pN.
  EXPECT_LT(sim_->back().transverse, 0.7 * sim_->front().transverse);
}

TEST(RbcStretchingData, ReadsTheMillsFileInItsColumnOrder) {
  const std::vector<MillsStretchingRow> rows = readMillsStretchingData(kMillsFile);
  ASSERT_EQ(rows.size(), 13u);
  EXPECT_DOUBLE_EQ(rows.front().forcePN, 0.0);
  EXPECT_DOUBLE_EQ(rows.back().forcePN, 192.688);
  // Last row: F, D_T mean, D_A mean, D_T low, D_T high, D_A low, D_A high.
  EXPECT_DOUBLE_EQ(rows.back().transverseMean, 4.257);
  EXPECT_DOUBLE_EQ(rows.back().axialMean, 15.261);
  EXPECT_DOUBLE_EQ(rows.back().transverseLow, 3.440);
  EXPECT_DOUBLE_EQ(rows.back().transverseHigh, 5.091);
  EXPECT_DOUBLE_EQ(rows.back().axialLow, 12.954);
  EXPECT_DOUBLE_EQ(rows.back().axialHigh, 17.650);
}

TEST(RbcStretchingData, RejectsMissingAndMalformedFiles) {
  EXPECT_THROW(readMillsStretchingData("/nonexistent/mills.dat"), InputError);
  const std::string path = ::testing::TempDir() + "rbcStretchingBad.dat";
  {
    std::ofstream f(path);
    f << "# header\n0 7.7 7.7 7.1 8.3 7.1\n";  // 6 numbers
  }
  EXPECT_THROW(readMillsStretchingData(path), InputError);
  {
    std::ofstream f(path);
    f << "0 7.7 7.7 8.3 7.1 7.1 8.4\n";  // D_T low > high
  }
  EXPECT_THROW(readMillsStretchingData(path), InputError);
  std::remove(path.c_str());
}

TEST(RbcStretchingDriver, RejectsInconsistentInput) {
  RbcCase c;
  RbcStretchingOptions o;
  o.relaxSteps = 0;
  o.averageSteps = 10;
  o.sampleEvery = 10;
  EXPECT_NO_THROW(runRbcStretching(c.params, c.mesh, {0.0}, o));

  RbcStretchingOptions bad = o;
  bad.transverse = Vec3(1, 1, 0);  // not perpendicular to x
  EXPECT_THROW(runRbcStretching(c.params, c.mesh, {0.0}, bad), InputError);
  bad = o;
  bad.contactFraction = 0.0;
  EXPECT_THROW(runRbcStretching(c.params, c.mesh, {1.0}, bad), InputError);
  bad = o;
  bad.averageSteps = 5;  // no sample
  EXPECT_THROW(runRbcStretching(c.params, c.mesh, {1.0}, bad), InputError);
  EXPECT_THROW(runRbcStretching(c.params, c.mesh, {-1.0}, o), InputError);
  ModelParameters withCore = c.params;
  withCore.hasCore = true;
  EXPECT_THROW(runRbcStretching(withCore, c.mesh, {0.0}, o), InputError);
  EXPECT_THROW(runRbcStretching(c.params, makeEvansFung(100, 7.82), {0.0}, o), InputError);
}

TEST(RbcStretchingDriver, ZeroForceKeepsTheCellAndAForcePullsItOut) {
  // Short runs: without load the diameters stay those of the mesh (7.8 um,
  // within 2 %); 100 pN on the 2 % patches lengthens it by > 30 % within
  // 3000 steps (the D_A relaxation time:
  // validation/rbcStretching/README.md).
  RbcCase c;
  RbcStretchingOptions o;
  o.relaxSteps = 2000;
  o.averageSteps = 1000;
  const double d0 = c.params.diameter;
  const std::vector<RbcStretchingPoint> r =
      runRbcStretching(c.params, c.mesh, {0.0, c.params.units.forceToModel(100e-12)}, o);
  EXPECT_NEAR(r[0].axial / d0, 1.0, 0.02);
  EXPECT_NEAR(r[0].transverse / d0, 1.0, 0.02);
  EXPECT_GT(r[1].axial / d0, 1.3);
  EXPECT_LT(r[1].transverse / d0, 0.85);
  EXPECT_EQ(r[1].samples, 20);
}

}  // namespace
}  // namespace dpd
