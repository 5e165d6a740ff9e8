// Bitwise fingerprint of the spheroid benchmark's trajectory (bench/README.md):
// the paper's shell alone and shell + core (as spheroidBench builds them),
// advanced n (shell) and n / 4 (with core) steps; prints a 64-bit hash of
// every bit of x, v, f and one of the energies. Two builds that print the
// same lines ran the same trajectory in every bit (used to check that a
// speed-up changed no number). Asserts nothing.
//
//   spheroidFingerprint [numSteps]     (default 300)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#include "parameterPresets.h"
#include "sphereMesh.h"
#include "spheroidModel.h"

namespace {

std::uint64_t fold(std::uint64_t h, double d) {  // FNV-1a-like over 64-bit words
  std::uint64_t b;
  std::memcpy(&b, &d, sizeof b);
  h ^= b;
  h *= 0x100000001b3ULL;
  return h ^ (h >> 29);
}

}  // namespace

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 300;
  if (n < 4) {
    std::fprintf(stderr, "usage: spheroidFingerprint [numSteps >= 4]\n");
    return 1;
  }
  for (const bool core : {false, true}) {
    dpd::SpheroidParameters in = dpd::paperTable1();
    in.hasCore = core;
    const dpd::TriMesh mesh = dpd::makeSphere(in.numVertices, 0.5 * in.d0Model);
    const dpd::ModelParameters p = dpd::deriveModelParameters(in, dpd::referenceShape(mesh));
    dpd::SpheroidModel model(p, mesh);
    model.advance(core ? n / 4 : n);
    std::uint64_t h = 1469598103934665603ULL;
    for (const dpd::Points* a : {&model.positions(), &model.velocities(), &model.forces()})
      for (long k = 0; k < a->size(); ++k) h = fold(h, a->data()[k]);
    const dpd::SpheroidEnergies& e = model.energies();
    std::uint64_t he = 1469598103934665603ULL;
    for (const double d : {e.membrane.inPlane, e.membrane.bending, e.membrane.areaGlobal,
                           e.membrane.areaLocal, e.membrane.volume, e.corePairs})
      he = fold(he, d);
    std::printf("%-10s %5ld steps: state %016llx energies %016llx (in-plane %.17g)\n",
                core ? "shell+core" : "shell", core ? n / 4 : n,
                static_cast<unsigned long long>(h), static_cast<unsigned long long>(he),
                e.membrane.inPlane);
  }
  return 0;
}
