// The fused edge pass (membraneEdgeForces.h) behind
// MembraneForceSet::computeWithViscosity: the same forces and energies as
// compute() + addMembraneViscosity() (separate kernels), for several POW
// exponents and per-hinge spontaneous angles, on a perturbed shell with
// random velocities; extra columns (core particles) are left untouched.
// Also the statistics of the membrane noise (membraneViscosity.h).
#include <gtest/gtest.h>

#include <cmath>

#include "membraneForces.h"
#include "membraneTestSupport.h"
#include "membraneViscosity.h"

namespace {

using namespace dpd;
using namespace membraneTest;

MembraneForceSet makeWlcSet(const TriMesh& mesh, const MeshTopology& topo, double m,
                            bool perHinge) {
  WlcPowParams p;
  p.kBT = 0.8;
  p.p = 0.15;
  p.m = m;
  BendingParams b{1.3, fedosovTheta0(mesh.numVertices()), {}, {}};
  if (perHinge) spontaneousAnglesFromShape(b, mesh.x, topo.dihedrals);
  return MembraneForceSet(mesh.tri, topo, makeWlcPowSprings(p, topo.edges, mesh.x), b,
                          makeAreaConstraint(2.0, 0.7, mesh.tri, mesh.x, AreaReference::Mean),
                          makeVolumeConstraint(3.0, mesh.tri, mesh.x));
}

TEST(MembraneEdgeForces, FusedPassEqualsSeparateKernels) {
  const TriMesh mesh = geodesicSphere(3, 4.0);  // 92 vertices
  const MeshTopology topo = buildTopology(mesh);
  const double edge = meanEdgeLength(mesh.x, topo.edges);
  const int nv = mesh.numVertices(), extra = 5;
  Points x = Points::Zero(3, nv + extra), v = Points::Zero(3, nv + extra);
  x.leftCols(nv) = 1.04 * perturbed(mesh.x, 0.07 * edge, 51);
  v.setRandom();
  const MembraneViscosityParams visc{1.5, 0.9, 0.6, false};
  const double dt = 0.01;
  struct Case {
    double m;
    bool perHinge;
  };
  for (const Case c : {Case{2.0, false}, Case{1.0, false}, Case{3.0, true}, Case{2.5, true}}) {
    const std::string what = "m = " + std::to_string(c.m) + (c.perHinge ? ", per hinge" : "");
    MembraneForceSet set = makeWlcSet(mesh, topo, c.m, c.perHinge);
    ASSERT_TRUE(set.fusesEdgeTerms(visc)) << what;
    // fused, on arrays with extra columns
    Points f = Points::Constant(3, nv + extra, 0.25);
    const EnergyBreakdown e = set.computeWithViscosity(x, v, visc, dt, 7, 11, f);
    // separate: compute() on the shell, then the viscosity kernel
    Points xs = x.leftCols(nv), g = Points::Zero(3, nv);
    const EnergyBreakdown ref = set.compute(xs, g);
    Points gv = Points::Zero(3, nv);
    addMembraneViscosity(visc, topo.edges, xs, Points(v.leftCols(nv)), dt, 7, 11, gv);
    g += gv;
    const double scale = g.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LT((f.leftCols(nv).array() - 0.25 - g.array()).abs().maxCoeff(), 1e-12 * scale)
        << what;
    EXPECT_EQ((f.rightCols(extra).array() - 0.25).abs().maxCoeff(), 0.0) << what;
    EXPECT_NEAR(e.inPlane, ref.inPlane, 1e-12 * std::abs(ref.inPlane)) << what;
    EXPECT_NEAR(e.bending, ref.bending, 1e-12 * std::abs(ref.bending)) << what;
    EXPECT_EQ(e.areaGlobal, ref.areaGlobal) << what;
    EXPECT_EQ(e.areaLocal, ref.areaLocal) << what;
    EXPECT_EQ(e.volume, ref.volume) << what;
    // the viscous part changes with the step (new random numbers)
    Points f2 = Points::Constant(3, nv + extra, 0.25);
    set.computeWithViscosity(x, v, visc, dt, 7, 12, f2);
    EXPECT_GT((f2 - f).cwiseAbs().maxCoeff(), 1e-3 * scale) << what;
  }
}

TEST(MembraneEdgeForces, OtherLawsAndGaussianNoiseTakeTheSeparateKernels) {
  const TriMesh mesh = geodesicSphere(2, 3.0);
  const MeshTopology topo = buildTopology(mesh);
  MembraneForceSet set(mesh.tri, topo, makeNeoHookeanTriangles(2.0, mesh.tri, mesh.x),
                       BendingParams{1.0, 0.1, {}, {}},
                       makeAreaConstraint(2.0, 0.7, mesh.tri, mesh.x, AreaReference::Mean),
                       makeVolumeConstraint(3.0, mesh.tri, mesh.x));
  const MembraneViscosityParams uniform{1.5, 0.9, 0.6, false}, gaussian{1.5, 0.9, 0.6, true};
  EXPECT_FALSE(set.fusesEdgeTerms(uniform));
  EXPECT_FALSE(makeWlcSet(mesh, topo, 2.0, false).fusesEdgeTerms(gaussian));
  // and the unfused path is compute() + addMembraneViscosity() exactly
  const Points x = perturbed(mesh.x, 0.05, 3);
  Points v = Points::Random(3, x.cols());
  Points f = Points::Zero(3, x.cols()), g = Points::Zero(3, x.cols());
  set.computeWithViscosity(x, v, uniform, 0.01, 1, 2, f);
  set.compute(x, g);
  addMembraneViscosity(uniform, topo.edges, x, v, 0.01, 1, 2, g);
  EXPECT_EQ((f - g).cwiseAbs().maxCoeff(), 0.0);
}

TEST(MembraneEdgeForces, RefusesArraysOfDifferentSizes) {
  const TriMesh mesh = geodesicSphere(2, 3.0);
  const MeshTopology topo = buildTopology(mesh);
  MembraneForceSet set = makeWlcSet(mesh, topo, 2.0, false);
  const MembraneViscosityParams visc{1.5, 0.9, 0.6, false};
  Points x = mesh.x, v = Points::Zero(3, x.cols() + 1), f = Points::Zero(3, x.cols());
  EXPECT_THROW(set.computeWithViscosity(x, v, visc, 0.01, 1, 2, f), InputError);
  Points xShort = mesh.x.leftCols(3), vShort = xShort, fShort = xShort;
  EXPECT_THROW(set.computeWithViscosity(xShort, vShort, visc, 0.01, 1, 2, fShort), InputError);
}

TEST(MembraneNoise, SymmetricZeroMeanUncorrelatedAcrossEdgesAndSteps) {
  // F^R for one unit vector e over 2e5 (edge, step) samples: symmetric in
  // (i, j); mean 0 (standard error of each component sqrt(var / 2e5),
  // tolerance 5 of them); the correlation of the same component between
  // neighbouring edges (i, i + 1) and (i + 1, i + 2), and between steps,
  // below 5 / sqrt(samples) = 0.011. (The covariance itself is checked
  // against 2 kBT (gammaT I + gammaC e e^T) / dt in dpdMembraneViscosityTest.)
  const MembraneViscosityParams p{1.5, 2.0, 0.7, false};
  const double dt = 0.01;
  const kmath::V3 e{0.6, 0.0, 0.8};
  const int nEdges = 20000, nSteps = 10;
  double sum[3] = {0, 0, 0}, sum2[3] = {0, 0, 0}, cross = 0.0, crossStep = 0.0;
  long n = 0;
  for (int step = 0; step < nSteps; ++step) {
    const MembraneNoise noise(p, dt, 9, step), next(p, dt, 9, step + 1);
    for (int i = 0; i < nEdges; ++i) {
      const kmath::V3 a = noise.force(i, i + 1, e), b = noise.force(i + 2, i + 1, e);
      const kmath::V3 a2 = noise.force(i + 1, i, e);
      ASSERT_EQ(a.x, a2.x);
      ASSERT_EQ(a.y, a2.y);
      ASSERT_EQ(a.z, a2.z);
      const double c[3] = {a.x, a.y, a.z};
      for (int d = 0; d < 3; ++d) sum[d] += c[d], sum2[d] += c[d] * c[d];
      cross += a.z * b.z;
      crossStep += a.z * next.force(i, i + 1, e).z;
      ++n;
    }
  }
  for (int d = 0; d < 3; ++d) {
    const double var = sum2[d] / n;
    ASSERT_GT(var, 0.0);
    EXPECT_LT(std::abs(sum[d] / n), 5.0 * std::sqrt(var / n)) << "component " << d;
  }
  EXPECT_LT(std::abs(cross / n) / (sum2[2] / n), 5.0 / std::sqrt(double(n)));
  EXPECT_LT(std::abs(crossStep / n) / (sum2[2] / n), 5.0 / std::sqrt(double(n)));
}

}  // namespace
