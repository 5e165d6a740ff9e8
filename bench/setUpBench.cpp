// Benchmark: the cost of the set-up and per-write-time steps that are not
// DPD steps, on one core: building the shell (makeSphere, 1940 vertices),
// the camera silhouette with its outline strain and the exact leak test of
// 6000 points (both every write time; the leak test by its ray count,
// countOutside, and by the solid-angle sum alone, windingNumber).
// Prints figures; asserts nothing (the tests check what they compute:
// tests/dpdCore/geometryTest.cpp, observablesSilhouetteTest.cpp,
// shellContainmentTest.cpp).
//
//   setUpBench [repeats]   (default 20)
//
// Each figure is the median over the repeats of CPU time per call.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "triMesh.h"
#include "counterRng.h"
#include "outlineStrain.h"
#include "shellContainment.h"
#include "silhouette.h"
#include "sphereMesh.h"

namespace {

double cpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

template <class F>
double medianSeconds(int repeats, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const double t0 = cpuSeconds();
    f();
    t.push_back(cpuSeconds() - t0);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;

  const double tSphere = medianSeconds(repeats, [] { (void)dpd::makeSphere(1940, 143.0); });
  std::printf("makeSphere(1940):                  %.4f s per call\n", tSphere);

  const dpd::TriMesh m = dpd::makeSphere(1940, 143.0);
  const dpd::MeshTopology topo = dpd::buildTopology(m);
  dpd::OutlineStrainTracker tracker;
  tracker.setReference(dpd::silhouette(m, topo, dpd::Camera::alongY()));
  double sum = 0;
  const double tOutline = medianSeconds(repeats, [&] {
    sum += tracker.measure(dpd::silhouette(m, topo, dpd::Camera::alongY())).meanStrain;
  });
  std::printf("silhouette + outline strain (1940): %.3f ms per call (strain %.1e)\n",
              1e3 * tOutline, sum);

  // 6000 points uniform in the cube [-150, 150]^3 around the sphere of
  // radius 143: about half inside
  const dpd::CounterRng rng(3, 0, 0);
  dpd::Points q(3, 6000);
  for (int i = 0; i < q.cols(); ++i)
    for (int d = 0; d < 3; ++d) q(d, i) = 150.0 * (2 * rng.uniform(i, d) - 1);
  int out = 0;
  const double tRay = medianSeconds(repeats, [&] { out = dpd::countOutside(m.x, m.tri, q); });
  int outW = 0;
  const double tWinding = medianSeconds(std::min(repeats, 3), [&] {
    outW = 0;
    for (int i = 0; i < q.cols(); ++i) outW += dpd::windingNumber(m.x, m.tri, q.col(i)) < 0.5;
  });
  std::printf("leak test, 6000 points (1940):      %.3f ms per call by rays, %.1f ms by solid angles"
              " (outside: %d, %d)\n", 1e3 * tRay, 1e3 * tWinding, out, outW);
  return 0;
}
