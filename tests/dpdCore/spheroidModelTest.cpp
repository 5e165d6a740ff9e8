// The assembled spheroid (shell + core): conservation, thermostat,
// containment, constraints under load, determinism and restarts.
#include <gtest/gtest.h>

#include <cmath>

#include "parameterPresets.h"
#include "shapeObservables.h"
#include "sphereMesh.h"
#include "spheroidModel.h"

namespace dpd {
namespace {

// A small spheroid with the paper's material and the paper's edge length
// (~12 um): 80 um, 162 vertices, ~130 core particles.
struct SmallSpheroid {
  TriMesh mesh;
  ModelParameters params;
  explicit SmallSpheroid(double diameter = 80e-6, int nv = 162) {
    SpheroidParameters in = paperTable1();
    in.diameter = diameter;
    in.numVertices = nv;
    in.d0Model = diameter / 1e-6;  // length unit 1 um
    mesh = makeSphere(nv, 0.5 * in.d0Model);
    params = deriveModelParameters(in, referenceShape(mesh));
  }
};

TEST(SpheroidModel, BuildsShellAndCore) {
  SmallSpheroid s;
  SpheroidModel model(s.params, s.mesh);
  EXPECT_EQ(model.numShell(), 162);
  EXPECT_EQ(model.numCore(), s.params.numCoreParticles);
  EXPECT_GT(model.numCore(), 50);
  EXPECT_EQ(model.countLeakedCore(), 0);
}

TEST(SpheroidModel, ConservesMomentumWithoutExternalForces) {
  SmallSpheroid s;
  SpheroidModel model(s.params, s.mesh);
  const Vec3 p0 = model.totalMomentum();
  const double scale = s.params.mass * model.velocities().colwise().norm().sum();
  model.advance(500);
  EXPECT_LT((model.totalMomentum() - p0).norm(), 1e-11 * scale);
}

TEST(SpheroidModel, EquipartitionGivesTheTemperature) {
  // Fluctuation-dissipation: the membrane viscosity's random force and the
  // core's DPD thermostat hold both at kBT (within 2 %). The core's
  // temperature has slow collective modes (the core turning inside the
  // shell), so it needs a few hundred particles: 120 um, 362 vertices,
  // ~440 core particles.
  SmallSpheroid s(120e-6, 362);
  SpheroidModel model(s.params, s.mesh);
  // The randomly packed core anneals for tens of time units after the
  // start (its conservative energy, a rc >> kBT, is released as heat;
  // doc/notes.md), so equilibrate 40 time units, then sample 40.
  const long equilibrate = std::lround(40.0 / s.params.timeStep);
  model.advance(equilibrate);
  double shell = 0.0, core = 0.0;
  const int samples = static_cast<int>(equilibrate / 10);
  for (int k = 0; k < samples; ++k) {
    model.advance(10);
    shell += model.shellTemperature();
    core += model.coreTemperature();
  }
  const double kBT = s.params.kBT;
  EXPECT_NEAR(shell / samples / kBT, 1.0, 0.02);
  EXPECT_NEAR(core / samples / kBT, 1.0, 0.02);
}

TEST(SpheroidModel, CompressionKeepsCoreInsideAndHoldsAreaAndVolume) {
  SmallSpheroid s;
  SpheroidModel model(s.params, s.mesh);
  const double A0 = surfaceArea(s.mesh), V0 = signedVolume(s.mesh);
  // A force that flattens the shell visibly: 0.5 mu0 D0 per side (the
  // paper's 2000 pN is 1.1 mu0 D0 on its 286 um shell).
  const double force = 0.5 * s.params.shearModulus * s.params.diameter;
  model.setLoad(compressionLoad(model.positions().leftCols(model.numShell()), force, 0.05));
  const Vec3 ext0 = model.shell().x.rowwise().maxCoeff() - model.shell().x.rowwise().minCoeff();
  model.advance(20000);
  const TriMesh shell = model.shell();
  const Vec3 ext = shell.x.rowwise().maxCoeff() - shell.x.rowwise().minCoeff();
  EXPECT_LT(ext.x(), 0.97 * ext0.x());  // squeezed along X and Y ...
  EXPECT_LT(ext.y(), 0.97 * ext0.y());
  EXPECT_GT(ext.z(), 1.02 * ext0.z());  // ... and elongated along Z
  EXPECT_EQ(model.countLeakedCore(), 0);
  EXPECT_NEAR(surfaceArea(shell) / A0, 1.0, 0.01);
  EXPECT_NEAR(signedVolume(shell) / V0, 1.0, 0.01);
}

TEST(SpheroidModel, SameSeedSameRunOtherSeedOtherRun) {
  SmallSpheroid s;
  SpheroidModel a(s.params, s.mesh), b(s.params, s.mesh);
  SpheroidModelOptions o;
  o.seed = 2;
  SpheroidModel c(s.params, s.mesh, o);
  a.advance(200);
  b.advance(200);
  c.advance(200);
  EXPECT_EQ((a.positions() - b.positions()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT((a.positions() - c.positions()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SpheroidModel, RestartContinuesBitwise) {
  SmallSpheroid s;
  SpheroidModel whole(s.params, s.mesh), first(s.params, s.mesh);
  whole.advance(300);
  first.advance(150);
  SpheroidModel second(s.params, s.mesh);
  second.setState(first.positions(), first.velocities(), first.forces(), first.stepCount());
  second.advance(150);
  EXPECT_EQ(second.stepCount(), whole.stepCount());
  EXPECT_EQ((second.positions() - whole.positions()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((second.velocities() - whole.velocities()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SpheroidModel, TooLargeTimeStepStopsWithInstabilityError) {
  SmallSpheroid s;
  s.params.timeStep *= 200.0;
  SpheroidModel model(s.params, s.mesh);
  EXPECT_THROW(model.advance(2000), InstabilityError);
}

TEST(SpheroidModel, NonFiniteForceStopsWithInstabilityErrorInThatStep) {
  // A force that is NaN or infinite makes a velocity non-finite in the
  // kick; the finiteness check at the end of step() must catch it then
  // (every entry of x and v is checked, the exponent-bit test in
  // checkFinite), before the next drift spreads it.
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    SmallSpheroid s;
    s.params.hasCore = false;
    SpheroidModel model(s.params, s.mesh);
    model.advance(2);
    const int nv = model.numShell();
    model.setExternalForce([&](const Points&, const Points&, double t, Points& f) {
      if (t > 3.5 * model.timeStep()) f(2, nv - 1) = bad;  // from step 4 on
    });
    model.step();  // step 3: finite
    try {
      model.step();
      FAIL() << "no InstabilityError for a force " << bad;
    } catch (const InstabilityError& e) {
      EXPECT_NE(std::string(e.what()).find("NaN or infinite at step 4"), std::string::npos)
          << e.what();
    }
  }
}

TEST(SpheroidModel, RefusesAStateOfTheWrongSize) {
  SmallSpheroid s;
  SpheroidModel model(s.params, s.mesh);
  Points x(3, 10), v(3, 10), f(3, 10);
  EXPECT_THROW(model.setState(x, v, f, 0), InputError);
}

}  // namespace
}  // namespace dpd
