// The generator's hidden effects and the modes decompose and degrade of
// modelGapSynthetic (modelGapSyntheticModes.h).
#include "modelGapSyntheticModes.h"

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "effects.h"
#include "series.h"
#include "spheroidDat.h"
#include "synthetic.h"
#include "workflow.h"

namespace modelGap {

namespace {

// RMSE per column class of a model series against observations at its best
// clock offset: mean strain, segment strains (RMS over the points), all
// (overallRmse: the mean square over every column, the workflow's measure).
struct Rmse {
  double strain = 0, segments = 0, all = 0, offset = 0;
};
Rmse rmseOf(const Observations& obs, const Series& m, double maxOffset) {
  const Evaluation e = evaluate(obs, [&](const ModelVariant&) { return m; }, {}, {}, {}, maxOffset);
  if (!e.ok) throw std::runtime_error("decompose: " + e.message);
  const std::vector<WindowStats> w = analyseGap(obs, m, e.offset, {});
  Rmse r;
  r.offset = e.offset;
  r.all = overallRmse(w);
  double ss = 0;
  int n = 0;
  for (const WindowStats& x : w) {
    if (x.column == "strain") r.strain = x.rmse;
    if (x.column.rfind("segmentStrain", 0) == 0) ss += x.rmse * x.rmse, ++n;
  }
  r.segments = n ? std::sqrt(ss / n) : 0.0;
  return r;
}

}  // namespace

bool hiddenVariant(const std::string& effect, ModelVariant& v, double s) {
  if (effect == "none") return true;
  if (effect == "tiltedContact") {
    v.contactTilt = s * 20 * 3.14159265358979323846 / 180;
    return true;
  }
  const size_t plus = effect.find('+');  // several: a+b
  if (plus != std::string::npos)
    return hiddenVariant(effect.substr(0, plus), v, s) && hiddenVariant(effect.substr(plus + 1), v, s);
  for (const Effect& e : defaultCatalogue())
    if (e.name == effect && !e.parameters.empty() && !e.needsCore) {
      for (const FreeParameter& p : e.parameters) {
        // beyond an upper bound that the workflow widens (effects.h,
        // widenUpperBoundsAt) is allowed: the data need not respect it
        const double x = s * p.nominal;
        const bool widenable = p.upper > p.initial;
        if (!(x >= p.lower && (x <= p.upper || widenable)) || !(s >= 0)) {
          std::cerr << "strength " << s << " gives " << p.name << " = " << x << ", outside its bounds ("
                    << p.lower << " " << p.upper << (widenable ? ", the upper one widened by the fit" : "")
                    << ")\n";
          return false;
        }
        p.set(v, x);
      }
      return true;
    }
  std::cerr << "unknown hidden effect " << effect << "\n";
  return false;
}

// Where the after-fit residual comes from (decompose mode): the data
// without noise are compared with (a) the noise itself, (b) the data's
// own resolution at the model's seed, (c) the workflow's coarse shell at
// the TRUE parameters (the best any fit of the right effect can do, up to
// the offset), (d) the same with the workflow's discretisation
// correction, (e) the coarse model as given (the effect's own size).
int decompose(const std::string& what, std::map<std::string, std::string>& o) {
  ModelVariant v;
  if (!hiddenVariant(what, v, std::stod(o["strength"]))) return 2;
  const std::uint64_t seed = std::stoull(o["seed"]);
  SyntheticOptions so;
  so.noiseFraction = std::stod(o["noise"]);
  so.clockOffset = std::stod(o["offset"]);
  so.noiseSeed = seed + 1000;
  CompressionSetup fine = smallShellSetup(std::stoi(o["dataVertices"]), seed);
  fine.sampleInterval = 0.0025;
  const Series sd = simulateCompression(fine, v);
  const DataTable noisy = syntheticDataFrom(sd, fine.numPoints, so);
  SyntheticOptions clean = so;
  clean.noiseFraction = 0;
  const DataTable exact = syntheticDataFrom(sd, fine.numPoints, clean);
  const std::vector<std::string> cols = compressionColumns(fine.numPoints);
  const Observations on = selectObservations(noisy, {}, cols);
  Observations oc = selectObservations(exact, {}, cols);
  oc.sigma = on.sigma;
  const double mo = 0.01;
  auto line = [](const std::string& what, const Rmse& r) {
    std::cout << "DECOMPOSE " << what << ": strain " << r.strain << " segments " << r.segments
              << " all " << r.all << " (offset " << r.offset << ")\n";
  };
  {
    Rmse r;
    double ss = 0, sn = 0;
    int n = 0;
    for (size_t c = 0; c < on.names.size(); ++c) {
      double s = 0;
      for (size_t i = 0; i < on.time.size(); ++i) s += std::pow(on.values[c][i] - oc.values[c][i], 2);
      s /= on.time.size();
      if (on.names[c] == "strain") r.strain = std::sqrt(s);
      if (on.names[c].rfind("segmentStrain", 0) == 0) sn += s, ++n;
      ss += s;
    }
    r.segments = std::sqrt(sn / n);
    r.all = std::sqrt(ss / on.names.size());
    line("noise (data - exact data)", r);
  }
  CompressionSetup fine1 = smallShellSetup(std::stoi(o["modelErrorVertices"]), 1);
  CompressionSetup coarse = smallShellSetup(std::stoi(o["modelVertices"]), 1);
  coarse.timeStep = std::min(stableTimeStep(coarse, {}), stableTimeStep(coarse, v));
  fine1.timeStep = std::min(stableTimeStep(fine1, {}), stableTimeStep(fine1, v));
  const Series f1 = simulateCompression(fine1, v), f0 = simulateCompression(fine1, {});
  const Series c1 = simulateCompression(coarse, v), c0 = simulateCompression(coarse, {});
  Series corr = c0;
  for (size_t c = 0; c < c0.names.size(); ++c) {
    const std::vector<double> y = resample(f0.time, f0.values[f0.find(c0.names[c])], c0.time);
    for (size_t i = 0; i < c0.time.size(); ++i) corr.values[c][i] = y[i] - c0.values[c][i];
  }
  line("correction shell, model seed, true parameters vs exact data (floor of a correction at the fit)", rmseOf(oc, f1, mo));
  line("correction shell, model seed, as given vs exact data", rmseOf(oc, f0, mo));
  line("coarse, true parameters vs exact data (resolution + seed)", rmseOf(oc, c1, mo));
  line("coarse + correction, true parameters vs exact data", rmseOf(oc, applyCorrection(c1, &corr), mo));
  line("coarse + correction, as given vs exact data (the effect)", rmseOf(oc, applyCorrection(c0, &corr), mo));
  line("coarse, as given vs exact data", rmseOf(oc, c0, mo));
  line("coarse + correction, true parameters vs noisy data", rmseOf(on, applyCorrection(c1, &corr), mo));
  line("coarse + correction, as given vs noisy data", rmseOf(on, applyCorrection(c0, &corr), mo));
  return 0;
}

// A flow run's spheroid.dat as measured data (degrade mode): noise of
// -noise x the strain range (syntheticDataFrom), the clock shifted by
// -offset, noise seed -seed + 1000
int degrade(const std::string& dat, const std::string& out, std::map<std::string, std::string>& o) {
  const Series s = readSpheroidDat(dat);
  int numPoints = 0;
  while (s.find("segmentStrain" + std::to_string(numPoints)) >= 0) ++numPoints;
  SyntheticOptions so;
  so.noiseFraction = std::stod(o["noise"]);
  so.clockOffset = std::stod(o["offset"]);
  so.noiseSeed = std::stoull(o["seed"]) + 1000;
  so.positionNoise = std::stod(o["positionNoise"]);
  so.columns = {"strain"};
  for (int k = 0; k < numPoints; ++k) so.columns.push_back("segmentStrain" + std::to_string(k));
  so.columns.push_back("projectedArea");
  so.columns.push_back("centroidZ");
  const DataTable t = syntheticDataFrom(s, numPoints, so);
  writeDataTable(out, t, "flow-through-constriction data of spheroidFoam (" + dat + "), noise " +
                             o["noise"] + " of the strain range, clock offset " + o["offset"] + " s");
  std::cout << "wrote " << out << ": " << t.numRows() << " rows\n";
  return 0;
}

}  // namespace modelGap
