// Sub-grid wall lubrication (wallLubrication.h): the plane Couette film
// force less its resolved part, tangential only, bounded at minGap, the
// vertex areas, and the fluctuation-dissipation temperature.
#include "wallLubrication.h"

#include <gtest/gtest.h>

#include <cmath>

#include "counterRng.h"
#include "sphereMesh.h"
#include "velocityVerlet.h"

using dpd::Points;
using dpd::Vec3;
using dpd::WallLubrication;

TEST(WallLubrication, CouetteFilmLessTheResolvedPart) {
  const WallLubrication lub{1.2e-3, 0.1, 0.0, 1.0};
  const double a = 2.0, d = 1.25, dP = 4.75;
  // the film's mu a/d less the mesh's mu a/dP
  EXPECT_NEAR(lub.friction(a, d, dP), 1.2e-3 * a * (1 / d - 1 / dP), 1e-15);
  // a film the mesh resolves: nothing to add
  EXPECT_EQ(lub.friction(a, dP, dP), 0.0);
  EXPECT_EQ(lub.friction(a, 2 * dP, dP), 0.0);
  // closer than minGap (or past the wall): bounded
  EXPECT_NEAR(lub.friction(a, 0.01, dP), 1.2e-3 * a * (1 / 0.1 - 1 / dP), 1e-15);
  EXPECT_NEAR(lub.friction(a, -1.0, dP), lub.friction(a, 0.1, dP), 1e-15);
  EXPECT_LT(lub.friction(a, -1.0, dP), lub.maxFriction(a));
  // monotone: the thinner the film, the larger the friction
  EXPECT_GT(lub.friction(a, 1.0, dP), lub.friction(a, 2.0, dP));
}

// The whole film (resolved part measured by the caller): Couette mu a/d at
// any d, bounded at minGap, and the corrected friction is it less mu a/dP.
TEST(WallLubrication, WholeFilmAtAnyThickness) {
  const WallLubrication lub{1.2e-3, 0.1, 0.0, 1.0};
  const double a = 2.0, dP = 3.0;
  for (const double d : {0.5, 2.9, 3.0, 3.5, 8.0}) {
    EXPECT_NEAR(lub.film(a, d), 1.2e-3 * a / d, 1e-15) << "d = " << d;
  }
  EXPECT_NEAR(lub.film(a, 0.01), lub.maxFriction(a), 1e-15);
  EXPECT_NEAR(lub.friction(a, 1.25, dP), lub.film(a, 1.25) - 1.2e-3 * a / dP, 1e-15);
  // beyond dP the film still shears (the corrected form gives nothing)
  EXPECT_GT(lub.film(a, 3.5), 0.0);
  EXPECT_EQ(lub.friction(a, 3.5, dP), 0.0);
}

TEST(WallLubrication, TangentialOnlyAndOpposingTheSliding) {
  const WallLubrication lub{1.0, 0.1, 0.0, 1.0};
  const Vec3 n = Vec3(1.0, 2.0, -2.0) / 3.0;
  const Vec3 v(0.3, -0.7, 1.1);
  const double gamma = 0.8;
  Vec3 f = Vec3::Zero();
  lub.addForce(gamma, n, v, Vec3(5.0, -3.0, 2.0), f);  // xi unused at kBT = 0
  EXPECT_NEAR(f.dot(n), 0.0, 1e-14);
  const Vec3 vt = v - n.dot(v) * n;
  EXPECT_NEAR((f + gamma * vt).norm(), 0.0, 1e-14);
  EXPECT_LT(f.dot(v), 0.0);  // dissipative
  // motion along the normal only: no force (the contact force holds d)
  Vec3 g = Vec3::Zero();
  lub.addForce(gamma, n, 2.0 * n, Vec3::Zero(), g);
  EXPECT_NEAR(g.norm(), 0.0, 1e-14);
}

TEST(WallLubrication, VertexAreasSumToTheSurface) {
  const dpd::TriMesh sphere = dpd::makeSphere(642, 1.0);
  Eigen::VectorXd a(sphere.numVertices());
  dpd::vertexAreas(sphere.tri, sphere.x, a);
  double total = 0.0;
  for (const dpd::Triangle& t : sphere.tri) {
    const Vec3 p = sphere.x.col(t[0]);
    total += 0.5 * (sphere.x.col(t[1]) - p).cross(sphere.x.col(t[2]) - p).norm();
  }
  EXPECT_NEAR(a.sum(), total, 1e-12 * total);
  EXPECT_GT(a.minCoeff(), 0.0);
  // a near-uniform shell: each vertex close to the mean
  EXPECT_LT(a.maxCoeff() / a.minCoeff(), 2.0);
}

// Particles with only the film force (random wall normals), integrated as
// the shell is (velocity Verlet): the tangential kinetic temperature is kBT,
// the normal velocity is untouched.
TEST(WallLubrication, FluctuationDissipationTemperature) {
  const int n = 2000;
  const double kBT = 0.7, dt = 0.01, gamma = 2.0;  // gamma dt/m = 0.02
  const WallLubrication lub{1.0, 0.1, kBT, dt};
  dpd::ParticleState s;
  s.resize(n);
  Points normal(3, n);
  const dpd::CounterRng init(11, 0, 99);
  for (int i = 0; i < n; ++i) {
    const Vec3 r(init.gaussian(i, 0), init.gaussian(i, 1), init.gaussian(i, 2));
    normal.col(i) = r.normalized();
    s.v.col(i) = 0.5 * normal.col(i);  // along the normal only
  }
  const dpd::VelocityVerlet vv(dt);
  std::uint64_t step = 0;
  auto force = [&](const Points&, const Points& v, Points& f) {
    const dpd::CounterRng rng(3, step, dpd::rngStream::wallLubrication);
    for (int i = 0; i < n; ++i) {
      const Vec3 xi(rng.gaussian(i, 0), rng.gaussian(i, 1), rng.gaussian(i, 2));
      Vec3 fi = Vec3::Zero();
      lub.addForce(gamma, normal.col(i), v.col(i), xi, fi);
      f.col(i) += fi;
    }
  };
  vv.initForces(s, force);
  double sum = 0.0;
  long samples = 0;
  const int equilibrate = 1000, measure = 5000;  // relaxation m/gamma = 50 steps
  for (int k = 0; k < equilibrate + measure; ++k) {
    ++step;
    vv.step(s, force);
    if (k < equilibrate) continue;
    for (int i = 0; i < n; ++i) {
      const Vec3 v = s.v.col(i);
      const Vec3 vt = v - normal.col(i).dot(v) * normal.col(i);
      sum += vt.squaredNorm() / 2.0;  // two tangential degrees of freedom
      ++samples;
    }
  }
  // ~2e5 independent samples per dof: 0.3 % statistical error; the
  // splitting error of velocity Verlet is O(gamma dt/m) = 0.02 x 1/2
  EXPECT_NEAR(sum / samples / kBT, 1.0, 0.015);
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(normal.col(i).dot(s.v.col(i)), 0.5, 1e-12);
  }
}
