// Resolution study of the modelGap compression (tutorials/modelGap/README.md,
// "Is the shell resolution-converged?"): one run of
// modelGap::simulateCompression on the 80 um shell, written as a table
// (time and every output column). Build against the CMake build:
//   W=$PWD; g++ -std=c++17 -O2 -I/usr/include/eigen3 -I$W/src/dpdCore
//     -I$W/src/modelGap tutorials/modelGap/validation/shellConvergence.cpp
//     -o shellConvergence -L$W/build/cmake/src/modelGap
//     -L$W/build/cmake/src/dpdCore -lmodelGap -ldpdCore
//     -Wl,-rpath,$W/build/cmake/src/modelGap:$W/build/cmake/src/dpdCore
// (one command). Run: ./shellConvergence -N 642 [-rho rho_s] [-T kelvin] [-dtf f] [-seed s]
//   [-out file]; compare with compareSeries.py a.dat b.dat ...
#include <cstdio>
#include <cstdlib>
#include <string>
#include <map>
#include <iostream>
#include "compressionModel.h"
#include "derivedProperties.h"
#include "sphereMesh.h"
using namespace modelGap;
int main(int argc, char** argv) {
  std::map<std::string, std::string> o = {{"N","162"},{"rho","0"},{"T","296.15"},{"dtf","1"},{"frac","0.05"},{"seed","1"},{"out","/dev/stdout"},{"visc","1"},{"props","0"}};
  for (int i = 1; i + 1 < argc; i += 2) o[std::string(argv[i]).substr(1)] = argv[i+1];
  CompressionSetup s;
  s.physical.diameter = 80e-6; s.physical.d0Model = 80;
  s.physical.numVertices = std::stoi(o["N"]);
  s.physical.hasCore = false;
  if (std::stod(o["rho"]) > 0) s.physical.shellSurfaceDensity = std::stod(o["rho"]);
  s.physical.temperature = std::stod(o["T"]);
  s.options.seed = std::stoull(o["seed"]);
  s.force = 560e-12;
  s.contactFraction = std::stod(o["frac"]);
  s.sampleInterval = 0.0025;
  ModelVariant v; v.membraneViscosityFactor = std::stod(o["visc"]);
  double dt = stableTimeStep(s, v);
  s.timeStep = 0.999 * dt * std::stod(o["dtf"]);  // 0.999: below the limit
  if (o["props"] == "1") {
    const dpd::TriMesh shell = dpd::makeSphere(s.physical.numVertices, 40);
    auto p = variantParameters(s, v, shell, false);
    std::cerr << dpd::derivedPropertiesTable(p);
  }
  std::fprintf(stderr, "N %d dt %g s\n", s.physical.numVertices, s.timeStep);
  Series r = simulateCompression(s, v);
  FILE* f = std::fopen(o["out"].c_str(), "w");
  std::fprintf(f, "# time");
  for (auto& n : r.names) std::fprintf(f, " %s", n.c_str());
  std::fprintf(f, "\n");
  for (size_t i = 0; i < r.time.size(); ++i) {
    std::fprintf(f, "%.6g", r.time[i]);
    for (auto& c : r.values) std::fprintf(f, " %.8g", c[i]);
    std::fprintf(f, "\n");
  }
  std::fclose(f);
}
