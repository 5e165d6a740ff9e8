// modelGapSynthetic: the discrepancy workflow on the compression model
// without OpenFOAM - synthetic data with a hidden effect, and the
// workflow's verdict on it (the proof of issue 7 and its CI tests).
//
// Usage:
//   modelGapSynthetic generate <effect|none> <data.dat> [options]
//   modelGapSynthetic run <data.dat> [options]
//   modelGapSynthetic hidden <effect|none|effect+effect> [options]   generate + run +
//       check: exit 0 if the hidden effect is named (none: nothing named)
//       and the gap shrinks by at least half; with -expect ambiguous, if
//       the round is ambiguous between the hidden effect and another and
//       a measurement that would separate them is proposed (and with
//       -followDesign 1, if the same hidden effect measured that way is
//       named); with -expect identified, if it is named (no gap criterion:
//       a weak effect's gap left is the shell's own error); with
//       -expect unexplained (an effect not in the catalogue, e.g.
//       tiltedContact), if the round says "unexplained" (and with
//       -expectHint <text>, its hint has the text); several
//       effects a+b (with -rounds 2): exit 0 if each is named once
//   modelGapSynthetic degrade <spheroid.dat> <data.dat> [options]   a
//       spheroidFoam run's postProcessing/spheroid/<t>/spheroid.dat made
//       into "measured" data as generate does (noise, clock offset; the
//       columns strain, segmentStrain<k>, projectedArea and centroidZ, the
//       position of the passage's phases, with -positionNoise [m] of
//       noise, default 2e-6: a pixel of a 2 um/pixel camera): the
//       paper's situation of
//       tutorials/modelGap/paper
//   modelGapSynthetic decompose <effect|none> [options]   where the
//       after-fit residual comes from: noise, the data's seed, the coarse
//       shell with and without the correction at the TRUE parameters
//       (lines "DECOMPOSE ...": RMSE of the mean strain, the segments and
//       all columns at each one's best clock offset; workflow.h)
// Options: -seed N (model seed of the data, default 11), -noise f (2e-2),
//   -strength s (1: the hidden effect at s x its nominal strength),
//   -offset s (4e-3), -dataVertices N (642), -modelVertices N (162),
//   -threads N (2), -rounds N (1), -report <dir> (write the report there)
//
// The experiment is the small shell of tutorials/spheroidCompression's
// -test (80 um, the force scaled with D0: 560 pN) under the schedule of
// compressionModel.h (ramp 0.02-0.05 s, hold to 0.12 s, release to 0.14 s,
// end 0.22 s), no core. Options also: -modelErrorVertices N (642; 0 = off),
// -fineEvaluations N (12: runs of that fine shell per fit, workflow.h),
// -maxEvaluations N (40: runs of the coarse surrogate per fit),
// -intervals 0|1 (1: the named effect's profile-likelihood interval,
// profile.h; the RESULT line then gives it with the truth),
// -checkInterval 0|1 (0; 1: hidden also fails unless it holds the truth),
// -experiment <name> (asMeasured: data and model under an alternative of
// experimentDesign.h), -design 0|1 (0: the separating measurement only
// for an ambiguous round; 1: always), -shapes <dir> (generate: also the
// data run's shell at every frame, for spheroidRenderFrames; synthetic.h).


#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>

#include "effects.h"
#include "modelGapSyntheticModes.h"
#include "plausibility.h"
#include "report.h"
#include "shellHooks.h"
#include "spheroidDat.h"
#include "synthetic.h"
#include "workflow.h"

using namespace modelGap;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: modelGapSynthetic generate|run|hidden|decompose|degrade <effect|none|data> [...]\n";
    return 2;
  }
  const std::string mode = argv[1], what = argv[2];
  std::map<std::string, std::string> o = {{"seed", "11"},          {"noise", "0.02"},
                                          {"offset", "0.004"},     {"dataVertices", "642"},
                                          {"modelVertices", "162"}, {"threads", "2"},
                                          {"rounds", "1"},         {"report", ""},
                                          {"modelErrorVertices", "642"}, {"fineEvaluations", "12"},
                                          {"maxEvaluations", "40"},
                                          {"positionNoise", "2e-6"}, {"strength", "1"},
                                          {"expect", "named"},     {"intervals", "1"},
                                          {"checkInterval", "0"},  {"experiment", "asMeasured"},
                                          {"design", "0"},         {"followDesign", "0"},
                                          {"shapes", ""},          {"expectHint", ""}};
  int a = 3;
  std::string out;
  if (mode == "generate" || mode == "degrade") {
    if (argc < 4) { std::cerr << mode << ": need <" << (mode == "generate" ? "effect" : "spheroid.dat") << "> <data.dat>\n"; return 2; }
    out = argv[3];
    a = 4;
  }
  for (; a < argc; ++a) {
    std::string k = argv[a];
    if (k.size() < 2 || k[0] != '-' || !o.count(k.substr(1)) || a + 1 >= argc) {
      std::cerr << "unknown option " << k << "\n";
      return 2;
    }
    o[k.substr(1)] = argv[++a];
  }
  if (o["expect"] != "named" && o["expect"] != "ambiguous" && o["expect"] != "identified" &&
      o["expect"] != "unexplained") {
    std::cerr << "-expect " << o["expect"] << ": expected named, identified, ambiguous or unexplained\n";
    return 2;
  }
  try {
    if (mode == "decompose") return decompose(what, o);
    if (mode == "degrade") return degrade(what, out, o);
    DataTable data;
    std::vector<double> knownSigma;  // per data column (hidden, generate)
    const std::uint64_t seed = std::stoull(o["seed"]);
    if (mode == "generate" || mode == "hidden") {
      ModelVariant v;
      if (!hiddenVariant(what, v, std::stod(o["strength"]))) return 2;
      SyntheticOptions so;
      so.noiseFraction = std::stod(o["noise"]);
      so.clockOffset = std::stod(o["offset"]);
      so.noiseSeed = seed + 1000;
      CompressionSetup fine = experimentByName(smallShellSetup(std::stoi(o["dataVertices"]), seed),
                                               o["experiment"]).setup;
      fine.sampleInterval = 0.0025;
      std::unique_ptr<ShapeSeriesWriter> shapes;
      if (!o["shapes"].empty()) {
        shapes = std::make_unique<ShapeSeriesWriter>(o["shapes"], so.clockOffset);
        fine.onSample = [&shapes](double t, const dpd::TriMesh& m) { shapes->write(t, m); };
      }
      data = syntheticData(fine, v, so, &knownSigma);
      data.file = "synthetic(" + what + ", seed " + o["seed"] + ")";
      if (shapes) {
        shapes->finish();
        std::cout << "wrote " << o["shapes"] << "/shell.series: " << shapes->numFrames() << " shapes\n";
      }
      if (mode == "generate") {
        writeDataTable(out, data, "synthetic compression data, hidden effect: see the generator");
        std::cout << "wrote " << out << "\n";
        return 0;
      }
    } else if (mode == "run") {
      data = readMeasuredData(what);
    } else {
      std::cerr << "unknown mode " << mode << "\n";
      return 2;
    }
    CompressionSetup model = experimentByName(smallShellSetup(std::stoi(o["modelVertices"]), 1),
                                              o["experiment"]).setup;
    WorkflowOptions wo;
    useShellHooks(wo);   // gnuplot for the report
    wo.calibration = {makeCalibration("shearModulus")};
    wo.catalogue = defaultCatalogue();
    wo.threads = std::stoi(o["threads"]);
    wo.maxEffects = std::stoi(o["rounds"]);
    wo.fit.maxOffset = 0.01;
    wo.fit.maxEvaluations = std::stoi(o["maxEvaluations"]);
    wo.modelErrorVertices = std::stoi(o["modelErrorVertices"]);
    wo.fineEvaluations = std::stoi(o["fineEvaluations"]);
    wo.intervals = o["intervals"] != "0";
    wo.designAlways = o["design"] != "0";
    const Observations obs = selectObservations(data, {}, compressionColumns(model.numPoints));
    for (const std::string& w : checkPlausible(obs, model)) std::cerr << "warning: " << w << "\n";
    for (size_t c = 0; c < obs.names.size(); ++c)
      if (c < 2 || obs.names[c] == "projectedArea")
        std::cout << "noise of " << obs.names[c] << ": " << obs.sigma[c] << "\n";
    const WorkflowResult r = runWorkflow(obs, model, wo);
    std::cout << summary(r);
    if (!o["report"].empty()) writeReport(o["report"], r.observations, r, wo);
    if (mode != "hidden") return 0;
    // The check, on the RMSE in excess of the KNOWN noise of the data (the
    // generator's sigma per column; the workflow itself only estimated it):
    // sqrt(mean over columns of max(RMSE_c^2 - sigma_c^2, 0)), phase "all";
    // the RMSE of a perfect model is the noise, not 0. The plain RMSE is
    // printed alongside.
    if (what.find('+') != std::string::npos) {  // several hidden: each named once, in any order
      std::vector<std::string> parts;
      for (size_t a = 0, b; a <= what.size(); a = b + 1) {
        b = std::min(what.find('+', a), what.size());
        parts.push_back(what.substr(a, b - a));
      }
      std::string named;
      for (const std::string& n : r.named) named += (named.empty() ? "" : ",") + n;
      std::cout << "RESULT hidden " << what << " strength " << o["strength"] << " seed " << seed << " named "
                << (named.empty() ? "none" : named) << "\n";
      bool all = r.named.size() == parts.size();
      for (const std::string& p : parts)
        all = all && std::find(r.named.begin(), r.named.end(), p) != r.named.end();
      return all ? 0 : 1;
    }
    const RoundResult& r0 = r.rounds.front();
    const std::string named = r0.named >= 0          ? r0.ranking[r0.named].effect.name
                              : r0.unexplained       ? "unexplained"
                              : r0.ambiguous.empty() ? "none"
                                                     : "ambiguous";
    auto excess = [&](const std::vector<WindowStats>& w) {
      double s = 0;
      int n = 0;
      for (const WindowStats& x : w) {
        if (x.phase != "all") continue;
        const int k = data.find(x.column) - 1;  // knownSigma is after time
        const double sk = k >= 0 && k < static_cast<int>(knownSigma.size()) ? knownSigma[k] : 0.0;
        s += std::max(x.rmse * x.rmse - sk * sk, 0.0), ++n;
      }
      return n ? std::sqrt(s / n) : 0.0;
    };
    const double before = excess(r0.gapOriginal), after = excess(r0.gapAfter);
    const double rb = overallRmse(r0.gapOriginal), ra = overallRmse(r0.gapAfter);
    std::string between;
    for (const std::string& n : r0.ambiguous) between += (between.empty() ? "" : ",") + n;
    std::cout << "RESULT hidden " << what << " strength " << o["strength"] << " seed " << seed
              << " named " << named << (between.empty() ? "" : " between " + between)
              << " gap beyond the known noise " << before << " -> " << after << " ratio "
              << (before > 0 ? after / before : 0) << "; RMSE " << rb << " -> " << ra << " ratio "
              << (rb > 0 ? ra / rb : 0);
    // The named effect's interval against the hidden truth (s x nominal)
    bool covered = false;
    if (r0.named >= 0 && named == what && !r0.ranking[r0.named].intervals.empty()) {
      const CandidateResult& c = r0.ranking[r0.named];
      const ProfileInterval& p = c.intervals.front();
      const double truth = std::stod(o["strength"]) * c.effect.parameters.front().nominal;
      covered = p.contains(truth);
      std::cout << "; interval " << p.lower << " " << p.upper << " open " << p.lowerOpen << p.upperOpen
                << " truth " << truth << " covered " << (covered ? "yes" : "no");
    }
    if (r0.design.best >= 0)
      std::cout << "; design " << r0.design.rows[r0.design.best].experiment << " expected "
                << r0.design.rows[r0.design.best].expectedDeltaBic << " asMeasured "
                << r0.design.rows[0].expectedDeltaBic;
    std::cout << "\n";
    if (o["checkInterval"] != "0" && !covered) return 1;  // the strength's interval must hold the truth
    if (o["expect"] == "ambiguous") {  // the hidden effect among those tied, and a measurement proposed
      if (std::find(r0.ambiguous.begin(), r0.ambiguous.end(), what) == r0.ambiguous.end() ||
          r0.design.best < 0)
        return 1;
      if (o["followDesign"] == "0") return 0;
      // The proposed measurement, made: the same hidden effect, data and
      // model under that experiment, must be named
      std::string cmd = "'" + std::string(argv[0]) + "' hidden " + what;
      for (const auto& [key, value] : o)
        if (key != "expect" && key != "experiment" && key != "followDesign" && key != "design" &&
            key != "report" && key != "intervals")
          cmd += " -" + key + " '" + value + "'";
      cmd += " -intervals 0 -expect identified -experiment " + r0.design.rows[r0.design.best].experiment;
      std::cout << "modelGapSynthetic: the proposed measurement: " << cmd << std::endl;
      return std::system(cmd.c_str()) == 0 ? 0 : 1;
    }
    if (o["expect"] == "unexplained")  // an effect not in the catalogue; -expectHint: a text of its hint
      return named == "unexplained" && r0.gapShape.hint.find(o["expectHint"]) != std::string::npos ? 0 : 1;
    if (named != what) return 1;
    if (o["expect"] == "identified") return 0;  // no gap criterion
    if (what != "none" && !(after <= 0.5 * before)) return 1;
    return 0;
  } catch (const DataError& e) {
    std::cerr << "modelGap: bad data: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "modelGap: " << e.what() << "\n";
    return 4;
  }
}
