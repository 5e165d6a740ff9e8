// Resolution study of the modelGap compression (tutorials/modelGap/README.md,
// "Is the shell resolution-converged?"): one run of
// modelGap::simulateCompression on the proof's small shell
// (smallShellSetup, synthetic.h), written as a table (time and every output
// column), to compare with tutorials/modelGap/validation/compareSeries.py.
//   modelGapShellConvergence -N 642 [-rho rho_s] [-T kelvin] [-dtf f]
//                            [-frac contact] [-visc factor] [-seed s]
//                            [-props 1] [-out file]
// -rho 0 (default): the DPD core's default density
// (dpd::kDefaultShellSurfaceDensity, the README's figures), not the proof's.
#include <cstdio>
#include <iostream>
#include <map>
#include <string>

#include "compressionModel.h"
#include "derivedProperties.h"
#include "sphereMesh.h"
#include "synthetic.h"

using namespace modelGap;

int main(int argc, char** argv) {
  std::map<std::string, std::string> o = {
      {"N", "162"},  {"rho", "0"},  {"T", "296.15"},       {"dtf", "1"},  {"frac", "0.05"},
      {"seed", "1"}, {"visc", "1"}, {"out", "/dev/stdout"}, {"props", "0"}};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = std::string(argv[i]).substr(1);
    if (argv[i][0] != '-' || !o.count(key)) {
      std::cerr << "modelGapShellConvergence: unknown option " << argv[i] << "\n";
      return 1;
    }
    o[key] = argv[i + 1];
  }
  CompressionSetup s = smallShellSetup(std::stoi(o["N"]), std::stoull(o["seed"]));
  const double rho = std::stod(o["rho"]);
  s.physical.shellSurfaceDensity = rho > 0 ? rho : dpd::kDefaultShellSurfaceDensity;
  s.physical.temperature = std::stod(o["T"]);
  s.contactFraction = std::stod(o["frac"]);
  s.sampleInterval = 0.0025;
  ModelVariant v;
  v.membraneViscosityFactor = std::stod(o["visc"]);
  s.timeStep = 0.999 * stableTimeStep(s, v) * std::stod(o["dtf"]);  // 0.999: below the limit
  if (o["props"] == "1") {
    const dpd::TriMesh shell = dpd::makeSphere(s.physical.numVertices, 0.5 * s.physical.d0Model);
    std::cerr << dpd::derivedPropertiesTable(variantParameters(s, v, shell, false));
  }
  std::cerr << "N " << s.physical.numVertices << " dt " << s.timeStep << " s\n";
  const Series r = simulateCompression(s, v);
  FILE* f = std::fopen(o["out"].c_str(), "w");
  if (!f) {
    std::cerr << "modelGapShellConvergence: cannot write " << o["out"] << "\n";
    return 1;
  }
  std::fprintf(f, "# time");
  for (const auto& n : r.names) std::fprintf(f, " %s", n.c_str());
  std::fprintf(f, "\n");
  for (size_t i = 0; i < r.time.size(); ++i) {
    std::fprintf(f, "%.6g", r.time[i]);
    for (const auto& c : r.values) std::fprintf(f, " %.8g", c[i]);
    std::fprintf(f, "\n");
  }
  std::fclose(f);
  return 0;
}
