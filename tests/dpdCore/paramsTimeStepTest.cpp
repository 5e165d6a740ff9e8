// Tests of the explicit time-step estimate (derivedProperties.h): each
// term's estimated fastest angular frequency against the largest eigenvalue
// of the actual Hessian (or friction matrix) of that term on the Table 1
// shell, measured by power iteration on finite differences of the force
// kernels; and the orderings a physicist expects (stiffer -> smaller dt,
// heavier -> larger dt, dt proportional to the safety factor).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <random>

#include "derivedProperties.h"
#include "membraneForces.h"
#include "membraneViscosity.h"
#include "parameterPresets.h"
#include "sphereMesh.h"

namespace {

using namespace dpd;

// Largest eigenvalue of the symmetric operator v -> -(g(x + h v) - g(x - h v)) / 2h
// (g = force, so this is the Hessian; g = friction force of velocities, the
// friction matrix): Rayleigh quotient after `iterations` power iterations.
// The Rayleigh quotient never exceeds the largest eigenvalue.
double largestEigenvalue(const std::function<void(const Points&, Points&)>& g, const Points& x,
                         double h, int iterations) {
  std::mt19937_64 rng(12345);
  std::normal_distribution<double> normal;
  Points v(3, x.cols());
  for (Eigen::Index i = 0; i < v.size(); ++i) v.data()[i] = normal(rng);
  v /= v.norm();
  Points fp(3, x.cols()), fm(3, x.cols()), hv(3, x.cols());
  double lambda = 0;
  for (int it = 0; it < iterations; ++it) {
    fp.setZero();
    fm.setZero();
    g(x + h * v, fp);
    g(x - h * v, fm);
    hv = -(fp - fm) / (2 * h);
    lambda = v.cwiseProduct(hv).sum();
    v = hv / hv.norm();
  }
  return lambda;
}

double estimatedOmega2(const TimeStepEstimate& e, const std::string& name) {
  for (const TimeStepTerm& t : e.terms) {
    if (t.name == name && t.shell) return t.friction ? t.rate : t.rate * t.rate;
  }
  ADD_FAILURE() << "no term " << name;
  return 0;
}

// The shell of Table 1 at rest (stress-free: per-edge spring rest lengths,
// per-triangle area targets), each term alone. Tolerance stated before the
// measurement: the flat-lattice estimate must be within 25 % of the true
// largest eigenvalue of the irregular sphere mesh.
TEST(ParamsTimeStep, TermEstimatesMatchMeasuredFastestModes) {
  const SpheroidParameters in = paperTable1();
  const TriMesh mesh = makeSphere(in.numVertices, 0.5 * in.d0Model);
  const MeshTopology topo = buildTopology(mesh);
  const ModelParameters p = deriveModelParameters(in, referenceShape(mesh));
  const TimeStepEstimate e = estimateTimeStep(p);

  WlcPowParams wp;
  wp.kBT = p.kBT;
  wp.p = p.p;
  wp.x0 = p.x0;
  wp.m = p.m;
  wp.restLength = SpringRestLength::PerEdge;
  auto measure = [&](bool springs, double kb, double ka, double kd, double kv) {
    MembraneForceSet set(mesh.tri, topo,
                         springs ? InPlaneLaw(makeWlcPowSprings(wp, topo.edges, mesh.x))
                                 : InPlaneLaw(WlcPowSprings{}),
                         BendingParams{kb, p.theta0},
                         makeAreaConstraint(ka, kd, mesh.tri, mesh.x, AreaReference::PerTriangle),
                         makeVolumeConstraint(kv, mesh.tri, mesh.x));
    return largestEigenvalue([&](const Points& y, Points& f) { set.compute(y, f); }, mesh.x,
                             1e-5 * p.l0, 300) /
           p.vertexMass;
  };
  struct Case {
    const char* name;
    double measured;
  };
  const Case cases[] = {
      {"WLC-POW springs", measure(true, 0, 0, 0, 0)},
      {"bending kb", measure(false, p.kb, 0, 0, 0)},
      {"local area constraint kd", measure(false, 0, 0, p.kd, 0)},
      {"global area constraint ka", measure(false, 0, p.ka, 0, 0)},
      {"volume constraint kv", measure(false, 0, 0, 0, p.kv)},
  };
  double sumEstimates = 0;
  for (const Case& c : cases) {
    const double est = estimatedOmega2(e, c.name);
    sumEstimates += est;
    std::cout << c.name << ": omega^2 estimated " << est << ", measured " << c.measured << "\n";
    EXPECT_NEAR(est / c.measured, 1.0, 0.25) << c.name;
  }
  // All terms together: the Weyl sum bounds the combined fastest mode from
  // above (it is what the estimate uses) without being absurdly loose.
  const double all = measure(true, p.kb, p.ka, p.kd, p.kv);
  std::cout << "all membrane terms: sum of estimates " << sumEstimates << ", measured " << all
            << "\n";
  EXPECT_GT(sumEstimates, all);
  EXPECT_LT(sumEstimates, 2.0 * all);

  // Membrane viscosity friction matrix (no noise: kBT = 0).
  const MembraneViscosityParams mv{p.gammaT, p.gammaC, 0.0, false};
  const double friction =
      largestEigenvalue(
          [&](const Points& vel, Points& f) {
            addMembraneViscosity(mv, topo.edges, mesh.x, vel, 1.0, 1, 0, f);
          },
          Points::Zero(3, mesh.numVertices()), 1.0, 300) /
      p.vertexMass;
  const double est = estimatedOmega2(e, "membrane viscosity gammaT, gammaC");
  std::cout << "membrane viscosity: lambda estimated " << est << ", measured " << friction << "\n";
  EXPECT_NEAR(est / friction, 1.0, 0.25);
}

TEST(ParamsTimeStep, PositiveAndOrderedSensibly) {
  const SpheroidParameters base = paperTable1();
  const ModelParameters p0 = deriveModelParameters(base);
  const double dt0 = stableTimeStep(p0);
  EXPECT_GT(dt0, 0.0);
  // Table 1: volume constraint is the fastest term, then bending, then
  // springs; the ~1e-3 model step is ~7e-5 s.
  const TimeStepEstimate e = estimateTimeStep(p0);
  EXPECT_GT(estimatedOmega2(e, "volume constraint kv"), estimatedOmega2(e, "bending kb"));
  EXPECT_GT(estimatedOmega2(e, "bending kb"), estimatedOmega2(e, "WLC-POW springs"));
  EXPECT_NE(e.limitingTerm.find("volume constraint kv"), std::string::npos) << e.limitingTerm;
  EXPECT_GT(dt0, 1e-4);
  EXPECT_LT(dt0, 1e-2);

  auto dtWith = [&](const std::function<void(SpheroidParameters&)>& change) {
    SpheroidParameters s = base;
    change(s);
    return stableTimeStep(deriveModelParameters(s));
  };
  // Stiffer -> smaller; softer -> larger.
  EXPECT_LT(dtWith([](SpheroidParameters& s) { s.kv *= 4; }), dt0);
  EXPECT_LT(dtWith([](SpheroidParameters& s) { s.bendingRigidity *= 4; }), dt0);
  EXPECT_GT(dtWith([](SpheroidParameters& s) { s.kv /= 4; }), dt0);
  // A heavier shell (elastic limit): dt grows as sqrt(mass).
  EXPECT_NEAR(dtWith([](SpheroidParameters& s) {
                s.shellSurfaceDensity *= 4;
                s.particleMass = 4;
              }) / dt0,
              2.0,
              1e-12);
  // Proportional to the safety factor.
  EXPECT_NEAR(dtWith([](SpheroidParameters& s) { s.timeStepSafety = 0.1; }) / dt0, 0.5, 1e-12);
  // A very viscous membrane makes friction the limit, and dt ~ 1/eta_m^M.
  const double dtVisc = dtWith([](SpheroidParameters& s) { s.membraneViscosityModel = 2000; });
  EXPECT_LT(dtVisc, dt0);
  SpheroidParameters viscous = base;
  viscous.membraneViscosityModel = 2000;
  EXPECT_NE(estimateTimeStep(deriveModelParameters(viscous)).limitingTerm.find("friction"),
            std::string::npos);
  EXPECT_NEAR(dtWith([](SpheroidParameters& s) { s.membraneViscosityModel = 4000; }) / dtVisc,
              0.5, 1e-12);
  // The core's terms are in the estimate only with a core.
  SpheroidParameters noCore = base;
  noCore.hasCore = false;
  for (const TimeStepTerm& t : estimateTimeStep(deriveModelParameters(noCore)).terms) {
    EXPECT_TRUE(t.shell) << t.name;
  }
}

}  // namespace
