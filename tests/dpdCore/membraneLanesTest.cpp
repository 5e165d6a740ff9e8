// The two-lane (SSE2) membrane passes (simdPack.h) give bitwise the numbers
// of the one-edge-at-a-time pass: the fused edge pass (membraneEdgeForces.h)
// against lanes = false, on a shell with an odd number of edges (so the
// one-by-one tail runs too), for several POW exponents and per-hinge
// angles; the fused geometry + volume pass of MembraneForceSet::measure
// against computeTriangleGeometry and enclosedVolume. Forces that share a
// vertex between the two lanes are summed in the scalar order, so these are
// EXPECT_EQ, not tolerances. Runtime: well under a second.
#include <gtest/gtest.h>

#include <cmath>

#include "membraneForces.h"
#include "membraneTestSupport.h"
#include "sphereMesh.h"

namespace {

using namespace dpd;
using namespace membraneTest;

TEST(MembraneLanes, FusedEdgePassEqualsOneEdgeAtATimeBitwise) {
  const TriMesh mesh = makeSphere(101, 5.0);  // odd: 3 Nv - 6 = 297 edges
  const MeshTopology topo = buildTopology(mesh);
  ASSERT_EQ(topo.edges.size() % 2, 1u);
  const double edge = meanEdgeLength(mesh.x, topo.edges);
  const int nv = mesh.numVertices();
  const Points x = 1.03 * perturbed(mesh.x, 0.08 * edge, 17);
  const Points v = Points::Random(3, nv);
  const MembraneViscosityParams visc{1.5, 0.9, 0.6, false};
  struct Case {
    double m;
    bool perHinge;
  };
  for (const Case c : {Case{2.0, false}, Case{1.0, false}, Case{3.0, true}, Case{2.5, true}}) {
    const std::string what = "m = " + std::to_string(c.m) + (c.perHinge ? ", per hinge" : "");
    WlcPowParams p;
    p.kBT = 0.8;
    p.p = 0.15;
    p.m = c.m;
    BendingParams b{1.3, fedosovTheta0(nv), {}, {}};
    if (c.perHinge) spontaneousAnglesFromShape(b, mesh.x, topo.dihedrals);
    MembraneForceSet set(mesh.tri, topo, makeWlcPowSprings(p, topo.edges, mesh.x), b,
                         makeAreaConstraint(2.0, 0.7, mesh.tri, mesh.x, AreaReference::Mean),
                         makeVolumeConstraint(3.0, mesh.tri, mesh.x));
    std::vector<MembraneEdge> edges;
    ASSERT_TRUE(makeMembraneEdges(std::get<WlcPowSprings>(set.inPlane()), set.hinges(), edges));
    double area, volume;
    set.measure(x, area, volume);
    const WlcPowSprings& springs = std::get<WlcPowSprings>(set.inPlane());
    Points f2 = Points::Constant(3, nv, 0.5), f1 = f2;
    const MembraneEdgeEnergies e2 = membraneEdgeForces(edges, springs, set.bending(),
                                                       set.geometry(), visc, 0.01, 3, 8, x, v, f2);
    const MembraneEdgeEnergies e1 = membraneEdgeForces(
        edges, springs, set.bending(), set.geometry(), visc, 0.01, 3, 8, x, v, f1, false);
    EXPECT_GT((f1.array() - 0.5).abs().maxCoeff(), 0.0) << what;
    EXPECT_EQ((f2 - f1).cwiseAbs().maxCoeff(), 0.0) << what;
    EXPECT_EQ(e2.spring, e1.spring) << what;
    EXPECT_EQ(e2.bending, e1.bending) << what;
    EXPECT_NE(e1.spring, 0.0) << what;
  }
}

TEST(MembraneLanes, EdgePassReportsTheSameSpringPastLmaxInEitherLane) {
  // One vertex pulled far out: its springs pass lmax. The two-lane pass
  // names the same spring (the first in edge order) as the one-by-one pass,
  // whichever lane it sits in; a NaN position is caught as well.
  const TriMesh mesh = makeSphere(101, 5.0);
  const MeshTopology topo = buildTopology(mesh);
  WlcPowParams p;
  p.kBT = 0.8;
  p.p = 0.15;
  MembraneForceSet set(mesh.tri, topo, makeWlcPowSprings(p, topo.edges, mesh.x),
                       BendingParams{1.0, fedosovTheta0(mesh.numVertices()), {}, {}},
                       makeAreaConstraint(2.0, 0.7, mesh.tri, mesh.x, AreaReference::Mean),
                       makeVolumeConstraint(3.0, mesh.tri, mesh.x));
  std::vector<MembraneEdge> edges;
  ASSERT_TRUE(makeMembraneEdges(std::get<WlcPowSprings>(set.inPlane()), set.hinges(), edges));
  const MembraneViscosityParams visc{1.5, 0.9, 0.6, false};
  const Points v = Points::Zero(3, mesh.numVertices());
  auto message = [&](const Points& x, bool lanes) {
    double a, vol;
    set.measure(x, a, vol);
    Points f = Points::Zero(3, x.cols());
    try {
      membraneEdgeForces(edges, std::get<WlcPowSprings>(set.inPlane()), set.bending(),
                         set.geometry(), visc, 0.01, 1, 1, x, v, f, lanes);
    } catch (const InstabilityError& e) {
      return std::string(e.what());
    }
    return std::string("no InstabilityError");
  };
  bool sawOddEdge = false, sawEvenEdge = false;
  for (int vertex = 0; vertex < 8; ++vertex) {
    Points x = mesh.x;
    x.col(vertex) *= 10.0;
    const std::string one = message(x, false);
    EXPECT_NE(one.find("lmax"), std::string::npos) << one;
    EXPECT_EQ(message(x, true), one);
    int first = 0;
    while (edges[first].i != vertex && edges[first].j != vertex) ++first;
    (first % 2 ? sawOddEdge : sawEvenEdge) = true;
    x = mesh.x;
    x(1, vertex) = std::nan("");
    EXPECT_NE(message(x, true).find("lmax"), std::string::npos);
  }
  EXPECT_TRUE(sawOddEdge && sawEvenEdge) << "both lanes must be exercised";
}

TEST(MembraneLanes, GeometryPassEqualsSeparateKernelsBitwise) {
  const TriMesh mesh = makeSphere(101, 5.0);
  const MeshTopology topo = buildTopology(mesh);
  const double edge = meanEdgeLength(mesh.x, topo.edges);
  const Points x = perturbed(mesh.x, 0.1 * edge, 5);
  WlcPowParams p;
  MembraneForceSet set(mesh.tri, topo, makeWlcPowSprings(p, topo.edges, mesh.x),
                       BendingParams{1.0, 0.1, {}, {}},
                       makeAreaConstraint(2.0, 0.7, mesh.tri, mesh.x, AreaReference::Mean),
                       makeVolumeConstraint(3.0, mesh.tri, mesh.x));
  double area, volume;
  set.measure(x, area, volume);
  TriangleGeometry ref(static_cast<int>(mesh.tri.size()));
  computeTriangleGeometry(mesh.tri, x, ref);
  const TriangleGeometry& geo = set.geometry();
  EXPECT_EQ((geo.normal - ref.normal).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((geo.area - ref.area).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((geo.invNormLength - ref.invNormLength).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(area, ref.totalArea);
  EXPECT_EQ(geo.totalArea, ref.totalArea);
  EXPECT_EQ(volume, enclosedVolume(mesh.tri, x, ref));
  EXPECT_GT(volume, 0.0);
}

}  // namespace
