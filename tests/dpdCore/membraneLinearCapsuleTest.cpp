// The in-plane laws of the capsule benchmarks against the small-deformation
// theory of a spherical membrane (Barthes-Biesel 1980): a sphere of radius a
// held in a pure straining flow E = diag(e, -e, 0) carries the rigid-sphere
// traction t = 5 mu E.n (its stresslet is 20/3 pi mu a^3 E). A membrane of
// shear modulus Gs and area modulus K in equilibrium under t takes the shape
// r = a (1 + A (nx^2 - ny^2)) with
//     A = 5/4 (mu e a / Gs) (3 + Gs/K),
// from the tangential and normal balances of tau = 2 Gs eps + (K - Gs) tr(eps) I
// for the l = 2 mode (derivation: tutorials/capsuleShear/README.md). In simple
// shear (e = G/2) this is Taylor's D = 5/4 (2 + nu_s)/(1 + nu_s) Ca with
// Ca = mu G a/Gs: 25/12 Ca for neo-Hookean (K = 3 Gs), i.e. 25/4 Ca on R&P's
// Es = 3 Gs. The dead load is applied to the triangulated sphere and the
// static shape found by damped dynamics, rigid-body modes projected out.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "membraneForces.h"
#include "neoHookeanTriangle.h"
#include "skalakTriangle.h"
#include "sphereMesh.h"

namespace {

using dpd::Points;
using dpd::Vec3;

// Equilibrium l = 2 amplitude A of the unit sphere (Gs = 1) under the
// straining traction of strength mu e = muE, for an in-plane force callable
template <class Forces>
double strainedAmplitude(const dpd::TriMesh& m, double muE, const Forces& forces) {
  const int n = static_cast<int>(m.x.cols());
  std::vector<double> area(n, 0.0);
  for (const auto& t : m.tri) {
    const Vec3 a = m.x.col(t[0]), b = m.x.col(t[1]), c = m.x.col(t[2]);
    const double A = 0.5 * (b - a).cross(c - a).norm();
    for (int k = 0; k < 3; ++k) area[t[k]] += A / 3.0;
  }
  Points load(3, n);
  for (int i = 0; i < n; ++i) {
    const Vec3 nn = m.x.col(i).normalized();
    load.col(i) = 5.0 * area[i] * Vec3(muE * nn.x(), -muE * nn.y(), 0.0);
  }
  Points x = m.x, v = Points::Zero(3, n), f(3, n);
  const double dt = 0.02;
  for (int it = 0; it < 60000; ++it) {
    f = load;
    forces(x, f);
    for (int i = 0; i < n; ++i) v.col(i) = 0.98 * v.col(i) + dt * f.col(i) / area[i];
    // no translation, no rotation (the load has neither force nor torque,
    // but the discrete sphere lets round-off drive them)
    Vec3 P = Vec3::Zero(), L = Vec3::Zero();
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    double M = 0.0;
    for (int i = 0; i < n; ++i) {
      P += area[i] * v.col(i);
      M += area[i];
    }
    for (int i = 0; i < n; ++i) v.col(i) -= P / M;
    for (int i = 0; i < n; ++i) {
      const Vec3 r = x.col(i);
      L += area[i] * r.cross(v.col(i));
      I += area[i] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    const Vec3 w = I.ldlt().solve(L);
    for (int i = 0; i < n; ++i) v.col(i) -= w.cross(Vec3(x.col(i)));
    x += dt * v;
  }
  double num = 0.0, den = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vec3 p = m.x.col(i).normalized();
    const double Y = p.x() * p.x() - p.y() * p.y();
    num += area[i] * Y * (x.col(i).norm() - m.x.col(i).norm());
    den += area[i] * Y * Y;
  }
  return num / den;
}

double theory(double muE, double Gs, double K) { return 1.25 * muE / Gs * (3.0 + Gs / K); }

TEST(MembraneLinearCapsule, NeoHookeanMatchesSmallDeformationTheory) {
  const dpd::TriMesh m = dpd::makeSphere(162, 1.0);
  const dpd::NeoHookeanTriangles nh = dpd::makeNeoHookeanTriangles(1.0, m.tri, m.x);
  const double muE = 0.002;
  const double A = strainedAmplitude(
      m, muE, [&](const Points& x, Points& f) { dpd::neoHookeanForces(nh, x, f); });
  // 25/6 mu e a/Gs; a shear modulus 3x off (the Es/Gs confusion) or an area
  // modulus of Gs instead of 3 Gs would be 67 % or 20 % off
  EXPECT_NEAR(A / theory(muE, 1.0, 3.0), 1.0, 0.02) << "A = " << A;
}

TEST(MembraneLinearCapsule, SkalakAreaModulusEntersAsTheorySays) {
  const dpd::TriMesh m = dpd::makeSphere(162, 1.0);
  const double muE = 0.002;
  for (const double C : {1.0, 10.0}) {
    const dpd::SkalakTriangles sk = dpd::makeSkalakTriangles(1.0, C, m.tri, m.x);
    const double A = strainedAmplitude(
        m, muE, [&](const Points& x, Points& f) { dpd::skalakForces(sk, x, f); });
    EXPECT_NEAR(A / theory(muE, 1.0, 1.0 + 2.0 * C), 1.0, 0.02) << "C = " << C << ", A = " << A;
  }
}

}  // namespace
