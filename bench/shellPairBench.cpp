// Benchmark: the cost of the forces between the shells of touching cells
// (bodyContact + bodyAdhesion of immersedSpheroidSet) per evaluation, on
// one core. Four cells of 642 vertices (radius 1), packed as a tetrahedron
// at the adhesion's gap, each vertex jittered by a random walk every
// evaluation (the DPD sub-steps). Three ways: each law with its own search
// at every evaluation; one shared search (ShellPairList, no skin) feeding
// both; the shared list with a Verlet skin of 1/4, 1/2 and all its range.
// Prints the CPU time per evaluation (less that of the jitter alone) and
// the number of searches; asserts nothing
// (tests/dpdCore/shellPairListTest.cpp checks that the three agree).
//
//   shellPairBench [evaluations] [step] [vertices] [cutoff]
//                  (defaults 400, 0.001, 642 and 0.1; contact range cutoff/2)
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <vector>

#include "counterRng.h"
#include "shellAdhesion.h"
#include "shellContact.h"
#include "sphereMesh.h"

namespace {

double cpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

struct Cells {
  std::vector<dpd::Points> x, F;
  std::vector<std::vector<dpd::Triangle>> tri;
  std::vector<dpd::ContactSurface> surfaces;
  std::vector<dpd::Points*> forces;
  std::vector<double> area;
};

Cells tetrahedron(int numVertices, double gap) {
  const dpd::TriMesh m = dpd::makeSphere(numVertices, 1.0);
  const double s = 2.0 + gap;  // centre distance
  const dpd::Vec3 c[4] = {{0, 0, 0}, {s, 0, 0}, {0.5 * s, 0.866 * s, 0},
                          {0.5 * s, 0.289 * s, 0.816 * s}};
  Cells cells;
  for (int b = 0; b < 4; ++b) {
    cells.x.push_back(m.x.colwise() + c[b]);
    cells.F.push_back(dpd::Points::Zero(3, m.numVertices()));
    cells.tri.push_back(m.tri);
    cells.area.push_back(4.0 * M_PI / m.numVertices());
  }
  for (int b = 0; b < 4; ++b) {
    cells.surfaces.push_back({&cells.x[b], &cells.tri[b]});
    cells.forces.push_back(&cells.F[b]);
  }
  return cells;
}

void jitter(Cells& cells, int n, double step) {
  for (std::size_t b = 0; b < cells.x.size(); ++b) {
    const dpd::CounterRng rng(b + 1, n, 0);
    for (int i = 0; i < cells.x[b].cols(); ++i)
      for (int d = 0; d < 3; ++d) cells.x[b](d, i) += step * rng.gaussian(i, d);
    cells.F[b].setZero();
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int evaluations = argc > 1 ? std::max(1, std::atoi(argv[1])) : 400;
  const double step = argc > 2 ? std::atof(argv[2]) : 0.001;
  const int numVertices = argc > 3 ? std::max(12, std::atoi(argv[3])) : 642;
  const double cutoff = argc > 4 ? std::atof(argv[4]) : 0.1;
  const double range = 0.5 * cutoff, gap = 0.2 * cutoff;
  dpd::ShellContact contact(range, 1.0);
  dpd::ShellAdhesion adhesion({1.0, gap, 0.1 * cutoff, cutoff});
  const double R = std::max(contact.searchRange(), cutoff);

  std::printf("shellPairBench: 4 cells x %d vertices, %d evaluations, jitter %g per"
              " evaluation (radius 1, contact range %g, adhesion cutoff %g)\n",
              numVertices, evaluations, step, range, cutoff);
  std::printf("%-34s %16s %10s\n", "way", "us/evaluation", "searches");
  double tJitter = 0.0;
  {
    Cells cells = tetrahedron(numVertices, gap);
    const double t0 = cpuSeconds();
    for (int n = 0; n < evaluations; ++n) jitter(cells, n, step);
    tJitter = (cpuSeconds() - t0) / evaluations;
  }
  const char* name[5] = {"own search per law", "one shared search", "shared list, skin = range/4",
                         "shared list, skin = range/2", "shared list, skin = range"};
  const double skin[5] = {0.0, 0.0, 0.25 * R, 0.5 * R, R};
  for (int way = 0; way < 5; ++way) {
    Cells cells = tetrahedron(numVertices, gap);
    dpd::ShellPairList list(skin[way]);
    double sum = 0.0;
    const double t0 = cpuSeconds();
    for (int n = 0; n < evaluations; ++n) {
      jitter(cells, n, step);
      if (way == 0) {
        sum += contact.addForces(cells.surfaces, cells.forces).energy;
        sum += adhesion.addForces(cells.surfaces, cells.area, cells.forces).energy;
      } else {
        const std::vector<dpd::VertexPair>& p = list.update(cells.surfaces, R, "bench");
        sum += contact.addForces(p, cells.forces).energy;
        sum += adhesion.addForces(p, cells.area, cells.forces).energy;
      }
    }
    const double t = (cpuSeconds() - t0) / evaluations - tJitter;
    const long searches = way == 0 ? 2L * evaluations : list.builds();
    std::printf("%-34s %16.1f %10ld   (energy sum %.6g)\n", name[way], 1e6 * t, searches, sum);
  }
  return 0;
}
