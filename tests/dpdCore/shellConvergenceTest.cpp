// Resolution convergence of the DPD shell under a compression load (the
// defect of issue 7's caveat: a shell whose answer depends on Nv).
//
// The experiment: the 80 um shell of tutorials/spheroidCompression -test
// and src/modelGap (paper material, no core, thermal noise on), the
// paper's compression (patchLoad.h: F on following patches of 5 % of the
// vertices at +-X, +-Y) ramped from 0 to F = 560 pN over 0.02 s and held
// to 0.06 s. Observable: the strain of the extent along X,
// e(t) = X(t)/X(0) - 1, sampled every 0.002 s. The shell is run at 42, 162
// and 642 vertices; the RMS difference of e over the run between
// successive resolutions must shrink with refinement, and 162 vs 642 must
// be small next to the peak strain.
//
// What it guards: the shell's mass. With one model mass per vertex (the
// former particleMass of every particle) the shell's total mass grows as
// Nv and so does its artificial inertia: the shell rings with a period
// ~ sqrt(Nv), and the differences GREW with Nv (on the modelGap schedule:
// tutorials/modelGap/doc/notes.md, "Is the shell resolution-converged?").
// The mass is now a surface density rho_s (spheroidParameters.h),
// each vertex carrying rho_s A0tot / Nv. The last test runs the old
// per-vertex mass as a control and checks that this test's criterion
// rejects it (so the criterion can fail).
//
// Runtime: the 642-vertex runs dominate.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "patchLoad.h"
#include "shapeObservables.h"
#include "sphereMesh.h"
#include "spheroidModel.h"

namespace {

constexpr double kRamp = 0.02, kEnd = 0.06, kSample = 0.002;  // [s]

// e(t) of the X extent at t = 0, kSample, ..., kEnd. rhoOverride > 0 sets
// the surface density, < 0 gives every vertex the mass 1 (the old model).
std::vector<double> extentStrain(int nv, double rhoOverride = 0) {
  dpd::SpheroidParameters in;
  in.diameter = 80e-6;
  in.d0Model = 80;
  in.numVertices = nv;
  in.hasCore = false;
  const dpd::TriMesh shell = dpd::makeSphere(nv, 0.5 * in.d0Model);
  const dpd::ReferenceShape ref = dpd::referenceShape(shell);
  if (rhoOverride > 0) in.shellSurfaceDensity = rhoOverride;
  if (rhoOverride < 0) in.shellSurfaceDensity = nv / ref.area;  // vertex mass 1
  const dpd::ModelParameters p = dpd::deriveModelParameters(in, ref);
  dpd::SpheroidModelOptions o;
  o.seed = 3;
  dpd::SpheroidModel model(p, shell, o);

  const double tau = p.units.toSI(dpd::Quantity::Time, 1.0);
  const double force = p.units.toModel(dpd::Quantity::Force, 560e-12);
  auto load = std::make_shared<dpd::PatchLoad>(dpd::compressionLoad(shell.x, force, 0.05));
  auto scratch = std::make_shared<dpd::Points>(3, nv);
  std::vector<dpd::Vec3> sides;
  for (const dpd::LoadPatch& lp : load->patches) sides.push_back(lp.direction);
  model.setExternalForce([=](const dpd::Points& x, const dpd::Points&, double t, dpd::Points& f) {
    const double s = std::min(1.0, t * tau / kRamp);
    for (size_t k = 0; k < sides.size(); ++k) load->patches[k].totalForce = -force * s * sides[k];
    scratch->setZero();
    load->apply(x, nv, *scratch);
    f.leftCols(nv) += *scratch;
  });

  const double x0 = dpd::extents(shell.x).x();
  const double dt = model.timeStep() * tau;
  const long every = std::lround(kSample / dt), n = std::lround(kEnd / kSample);
  std::vector<double> e{0.0};
  for (long k = 1; k <= n; ++k) {
    model.advance(every);
    e.push_back(dpd::extents(model.positions().leftCols(nv)).x() / x0 - 1.0);
  }
  return e;
}

double rmsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s / a.size());
}

double peak(const std::vector<double>& a) {
  double m = 0;
  for (double v : a) m = std::max(m, std::abs(v));
  return m;
}

struct Study {
  double d1 = 0, d2 = 0, peak = 0;  // RMS(162 - 42), RMS(642 - 162), max |e(642)|
};

Study study(double rhoOverride) {
  const std::vector<double> e42 = extentStrain(42, rhoOverride);
  const std::vector<double> e162 = extentStrain(162, rhoOverride);
  const std::vector<double> e642 = extentStrain(642, rhoOverride);
  Study s{rmsDifference(e42, e162), rmsDifference(e162, e642), peak(e642)};
  std::printf("RMS(e162 - e42) = %.4g, RMS(e642 - e162) = %.4g, peak |e642| = %.4g\n", s.d1,
              s.d2, s.peak);
  return s;
}

// The criterion: the difference shrinks by at least a factor 2 per
// refinement (a first-order scheme in l0 ~ Nv^-1/2 shrinks by 2 per factor
// 4 in Nv) and 162 vs 642 stays below 10 % of the peak strain.
bool converges(const Study& s) { return s.d2 < 0.5 * s.d1 && s.d2 < 0.1 * s.peak; }

TEST(ShellConvergence, CompressionStrainConvergesWithResolution) {
  const Study s = study(0);
  EXPECT_GT(s.peak, 0.05);  // the load deforms the shell
  EXPECT_LT(s.d2, 0.5 * s.d1);
  EXPECT_LT(s.d2, 0.1 * s.peak);
}

TEST(ShellConvergence, ControlFixedMassPerVertexIsRejected) {
  // The former model (mass 1 per vertex): the same criterion must fail.
  EXPECT_FALSE(converges(study(-1)));
}

TEST(ShellConvergence, VertexMassIsSurfaceDensityTimesAreaPerVertex) {
  for (int nv : {162, 642}) {
    dpd::SpheroidParameters in;
    in.numVertices = nv;
    in.hasCore = false;
    const dpd::ModelParameters p = dpd::deriveModelParameters(in);
    EXPECT_NEAR(p.vertexMass * nv, in.shellSurfaceDensity * p.areaTotal, 1e-9 * p.areaTotal);
  }
  // The paper's shell keeps one model mass per vertex (up to the
  // inscribed mesh's area, here the sphere's).
  const dpd::ModelParameters p = dpd::deriveModelParameters(dpd::SpheroidParameters{});
  EXPECT_NEAR(p.vertexMass, 1.0, 1e-3);
}

}  // namespace
