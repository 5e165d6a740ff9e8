#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace modelGap {

namespace {

std::string fmt(double x, int p = 3) {
  std::ostringstream o;
  o << std::setprecision(p) << x;
  return o.str();
}

void gapTable(std::ostream& md, const std::vector<WindowStats>& w, const std::string& column) {
  md << "| phase | n | RMSE | max error | gap beyond noise | chi2/n | z | significant |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const WindowStats& s : w)
    if (s.column == column)
      md << "| " << s.phase << " | " << s.n << " | " << fmt(s.rmse) << " | " << fmt(s.maxError) << " | "
         << fmt(s.gap) << " | " << fmt(s.chi2 / s.n) << " | " << fmt(s.z) << " | "
         << (s.significant ? "**yes**" : "no") << " |\n";
}

void writeSeries(const std::string& file, const Observations& obs, const std::vector<const Series*>& models,
                 const std::vector<double>& offsets) {
  std::ofstream o(file);
  o << "# time[s] then per observable: data, then each model (at the data times)\n# columns:";
  for (const std::string& n : obs.names) o << " " << n;
  o << "\n" << std::setprecision(8);
  std::vector<std::vector<std::vector<double>>> m;
  for (size_t k = 0; k < models.size(); ++k) m.push_back(modelAtData(obs, *models[k], offsets[k]));
  for (size_t i = 0; i < obs.time.size(); ++i) {
    o << obs.time[i];
    for (size_t c = 0; c < obs.names.size(); ++c) {
      o << " " << obs.values[c][i];
      for (const auto& mk : m) o << " " << mk[c][i];
    }
    o << "\n";
  }
}

// The named effect's strength: the profile-likelihood intervals
// (profile.h), the curvature's correlations and its least identified
// direction (fit.h)
void strengthSection(std::ostream& md, const CandidateResult& c, double overdispersion) {
  md << "\n### Strength of " << c.effect.name << "\n\n";
  if (c.intervals.empty()) md << "No profile-likelihood interval was computed.\n";
  const size_t first = c.parameters.size() - std::min(c.parameters.size(), c.intervals.size());
  for (size_t q = 0; q < c.intervals.size(); ++q) {
    const ProfileInterval& p = c.intervals[q];
    md << "- " << p.parameter << ": best " << fmt(p.best);
    if (first + q < c.fit.values.size() && p.best != c.fit.values[first + q])
      md << " (the profile's minimum; the fit had stopped at " << fmt(c.fit.values[first + q]) << ")";
    md << ", interval " << describe(p)
       << " (profile likelihood: the calibration refitted at each of " << p.points.size()
       << " points, chi2 rise " << fmt(p.level) << " = " << fmt(p.level / std::max(1.0, overdispersion))
       << " x the overdispersion; " << p.runs << " runs). The profile alone gives " << fmt(p.profileLower)
       << " to " << fmt(p.profileUpper) << "; each side is widened by the shell's share " << fmt(p.modelError)
       << ", the estimate's shift from the coarse shell alone to the fine one (workflow.h).";
    if (p.lowerOpen || p.upperOpen)
      md << " An end marked open is where the search stopped (a bound, or a run that failed) "
            "with the misfit still inside the level: the data do not close the interval there.";
    md << "\n";
  }
  const size_t k = c.parameters.size();
  if (k > 1 && c.fit.correlations.size() == k * k) {
    md << "\nCorrelations of the fitted parameters (from the misfit's curvature):";
    for (size_t a = 0; a < k; ++a)
      for (size_t b = 0; b < a; ++b)
        md << " " << c.parameters[a].name << " with " << c.parameters[b].name << " "
           << fmt(c.fit.correlations[a * k + b], 2) << ";";
    md << "\n";
  }
  if (k > 1 && c.fit.weakDirection.size() == k) {
    md << "\nLeast identified direction (unit coordinates of the fit, fit.h):";
    for (size_t a = 0; a < k; ++a) md << " " << fmt(c.fit.weakDirection[a], 2) << " " << c.parameters[a].name;
    md << "; standard deviation along it " << fmt(c.fit.weakSigma, 2)
       << (std::isfinite(c.fit.weakSigma) ? "" : " (flat: not identified)") << ".\n";
  }
}

// Which measurement would separate the two best (experimentDesign.h)
void designSection(std::ostream& md, const DesignResult& d, double threshold) {
  md << "\n### Which measurement would separate " << d.a << " and " << d.b << "\n\n"
     << "Both at their fits, simulated under other experiments; the expected dBIC between them is the "
        "harder direction's chi2 of one against the other's noise-free prediction at the data's noise, "
        "over the overdispersion (src/modelGap/experimentDesign.h).\n\n"
     << "| experiment | what changes | expected chi2, " << d.a << " true | " << d.b
     << " true | expected dBIC |\n| --- | --- | --- | --- | --- |\n";
  for (size_t j = 0; j < d.rows.size(); ++j) {
    const DesignRow& r = d.rows[j];
    const bool best = static_cast<int>(j) == d.best;
    md << "| " << (best ? "**" + r.experiment + "**" : r.experiment) << " | " << r.description << " | ";
    if (r.ok)
      md << fmt(r.ab, 4) << " | " << fmt(r.ba, 4) << " | " << fmt(r.expectedDeltaBic, 4) << " |\n";
    else
      md << "failed: " << r.message << " | | |\n";
  }
  if (d.best >= 0)
    md << "\nRecommended: **" << d.rows[d.best].experiment << "** (" << d.rows[d.best].description
       << "), expected dBIC " << fmt(d.rows[d.best].expectedDeltaBic, 4)
       << (d.rows[d.best].expectedDeltaBic > threshold ? ", above" : ", still below") << " the threshold "
       << threshold << ".\n";
}

// A significant gap no candidate closes (unexplainedGap.h): where it is
// left and the residual's terms
void unexplainedSection(std::ostream& md, const RoundResult& rr) {
  const GapShape& g = rr.gapShape;
  md << "\n### Unexplained gap\n\nThe best candidate leaves " << fmt(rr.gapLeft.left) << " of the recalibrated "
     << "model's gap " << fmt(rr.gapLeft.calibrated) << " beyond the noise: more than half of it, and more than "
     << "the model's own resolution error " << fmt(rr.gapLeft.floor) << " (the coarse-to-fine shell "
     << "difference; src/modelGap/unexplainedGap.h). Hint: " << g.hint << ".\n\n"
     << "Where (the best candidate's gap beyond the noise): phases";
  for (const auto& p : g.phases) md << " " << p.first << " " << fmt(p.second) << ";";
  md << " outline points";
  for (size_t k = 0; k < g.points.size() && k < 3; ++k) md << " " << g.points[k].first << " " << fmt(g.points[k].second) << ";";
  md << "\n\nThe recalibrated model's residual of the segment strains on the library g(t) h(theta) "
     << "(sparse regression, SINDy; R^2 " << fmt(g.explained, 3) << "):\n\n"
     << "| time term g | angular pattern h | coefficient [sigma] | share | pattern of a catalogue effect |\n"
     << "| --- | --- | --- | --- | --- |\n";
  for (const ResidualTerm& t : g.terms)
    md << "| " << t.time << " | " << t.pattern << " | " << fmt(t.coefficient, 3) << " | " << fmt(t.share, 2)
       << " | " << (t.asymmetric ? "**no**" : "yes") << " |\n";
}

}  // namespace

void writeReport(const std::string& dir, const Observations& obs, const WorkflowResult& r,
                 const WorkflowOptions& opt) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  std::ofstream md(dir + "/report.md");
  md << "# Model gap report\n\nData: `" << obs.file << "`, " << obs.time.size() << " frames, "
     << obs.names.size() << " observables (" << r.numSamples << " samples). Noise per observable ";
  md << "(estimated from second differences unless given): ";
  for (size_t c = 0; c < obs.names.size() && c < 3; ++c)
    md << obs.names[c] << " " << fmt(obs.sigma[c]) << (obs.sigmaEstimated[c] ? " (est.)" : "") << "; ";
  md << "...\n\nDecision rule: dBIC = BIC(recalibrated) - BIC(candidate) > " << opt.bicThreshold
     << " (\"very strong\", Kass & Raftery 1995) and a significant gap (z > 3) in some phase; "
        "a candidate within " << opt.bicThreshold << " of another makes the round ambiguous "
        "(none named); a significant gap that the best candidate does not close (it leaves more "
        "than half of it, and more than the model's resolution error) is unexplained.\n";
  if (opt.modelErrorVertices > 0)
    md << "\nShells: every fit searches on the coarse shell plus the discretisation correction "
          "(RMS on " << obs.names[0] << " " << fmt(r.sigmaModel.empty() ? 0.0 : r.sigmaModel[0])
       << " at the model as given) and ends with " << opt.fineEvaluations << " runs of the "
       << opt.modelErrorVertices << "-vertex shell itself; every chi2, gap and plot below is the "
          "fine shell's (src/modelGap/workflow.h).\n";
  for (size_t k = 0; k < r.rounds.size(); ++k) {
    const RoundResult& rr = r.rounds[k];
    const std::string tag = "round" + std::to_string(k + 1);
    md << "\n## Round " << k + 1 << ": " << rr.verdict << "\n\n";
    if (!rr.baseEffects.empty()) {
      md << "Model: as given plus";
      for (const std::string& e : rr.baseEffects) md << " " << e;
      md << ".\n\n";
    }
    md << "DPD time step " << fmt(rr.timeStep) << " s; wall-clock " << fmt(rr.wallSeconds) << " s.\n\n";
    md << "Clock offset (data - model): as given " << fmt(rr.original.offset * 1e3) << " ms, recalibrated "
       << fmt(rr.calibrated.offset * 1e3) << " ms.\n\n";
    md << "### Where the gap is (recalibrated model, mean strain)\n\n";
    gapTable(md, rr.gapCalibrated, obs.names[0]);
    md << "\nPer outline point (segment strains, whole record):\n\n| observable | RMSE | gap | z | significant |\n| --- | --- | --- | --- | --- |\n";
    for (const WindowStats& s : rr.gapCalibrated)
      if (s.phase == "all")
        md << "| " << s.column << " | " << fmt(s.rmse) << " | " << fmt(s.gap) << " | " << fmt(s.z) << " | "
           << (s.significant ? "**yes**" : "no") << " |\n";
    md << "\n### Ranking\n\nOverdispersion c = " << fmt(rr.overdispersion, 3)
       << " (the best model's chi2/dof times its residual's correlation time " << fmt(rr.correlationTime, 3)
       << ", at least 1; every chi2 is divided by it before BIC and AIC).\n\n"
       << "Recalibrated model: chi2 " << fmt(rr.calibrated.chi2, 6) << ", k = " << rr.kCalibrated
       << ", BIC " << fmt(rr.bicCalibrated, 6);
    for (size_t j = 0; j < rr.calibrated.values.size() && j < opt.calibration.size(); ++j)
      md << "; " << opt.calibration[j].name << " = " << fmt(rr.calibrated.values[j]) << " +- "
         << fmt(rr.calibrated.sigmas.size() > j ? rr.calibrated.sigmas[j] : 0.0);
    md << ".\n\n| rank | effect | status | dBIC | dAIC | signature corr. | fitted parameters | runs | note |\n"
       << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (size_t j = 0; j < rr.ranking.size(); ++j) {
      const CandidateResult& c = rr.ranking[j];
      md << "| " << j + 1 << " | " << (static_cast<int>(j) == rr.named ? "**" + c.effect.name + "**" : c.effect.name)
         << " | " << c.status << " | ";
      if (c.status == "ok") {
        md << fmt(c.deltaBic, 4) << " | " << fmt(c.deltaAic, 4) << " | " << fmt(c.signatureCorrelation, 2) << " | ";
        for (size_t q = 0; q < c.parameters.size() && q < c.fit.values.size(); ++q)
          md << c.parameters[q].name << " = " << fmt(c.fit.values[q]) << " +- "
             << fmt(q < c.fit.sigmas.size() ? c.fit.sigmas[q] : 0.0) << " " << c.parameters[q].unit << "<br>";
        md << "clock offset " << fmt(c.fit.offset * 1e3) << " ms";
        md << " | " << c.fit.evaluations << " | ";
      } else {
        md << " | | | | | ";
      }
      md << c.message << " |\n";
    }
    md << "\nAn uncertainty +- inf: the misfit's curvature there is not positive definite (a "
          "parameter at its bound, or the misfit flat or not smooth in it; fit.h).\n";
    if (rr.named >= 0) strengthSection(md, rr.ranking[rr.named], rr.overdispersion);
    if (rr.unexplained) unexplainedSection(md, rr);
    if (!rr.design.rows.empty()) designSection(md, rr.design, opt.bicThreshold);
    md << "\nExpected signatures:\n\n";
    for (const CandidateResult& c : rr.ranking) md << "- " << c.effect.name << ": " << c.effect.signature << "\n";
    md << "\n### Gap before and after (mean over observables, phase \"all\")\n\n"
       << "| model | RMSE | gap beyond noise |\n| --- | --- | --- |\n"
       << "| as given | " << fmt(overallRmse(rr.gapOriginal)) << " | " << fmt(overallGap(rr.gapOriginal)) << " |\n"
       << "| recalibrated | " << fmt(overallRmse(rr.gapCalibrated)) << " | " << fmt(overallGap(rr.gapCalibrated)) << " |\n"
       << "| with the named effect | " << fmt(overallRmse(rr.gapAfter)) << " | " << fmt(overallGap(rr.gapAfter)) << " |\n\n";
    md << "Per phase, mean strain, after:\n\n";
    gapTable(md, rr.gapAfter, obs.names[0]);

    // Plot data
    const Series& after = rr.named >= 0 ? rr.ranking[rr.named].fit.series : rr.calibrated.series;
    const double offAfter = rr.named >= 0 ? rr.ranking[rr.named].fit.offset : rr.calibrated.offset;
    writeSeries(dir + "/" + tag + ".dat", obs, {&rr.original.series, &after}, {rr.original.offset, offAfter});
    std::ofstream gp(dir + "/" + tag + ".gp");
    gp << "set terminal pngcairo size 1000,700\nset output '" << tag << ".png'\n"
       << "set multiplot layout 2,1\nset xlabel 'time [s]'\nset key outside right\n";
    for (int c : {0, 1}) {
      if (c >= static_cast<int>(obs.names.size())) break;
      const int base = 2 + 3 * c;
      gp << "set ylabel '" << obs.names[c] << " [-]'\nplot '" << tag << ".dat' u 1:" << base
         << " w p pt 7 ps 0.4 t 'data', '' u 1:" << base + 1 << " w l lw 2 t 'model as given', '' u 1:"
         << base + 2 << " w l lw 2 t '" << (rr.named >= 0 ? "with " + rr.ranking[rr.named].effect.name : "recalibrated")
         << "'\n";
    }
    gp << "unset multiplot\n";
    gp.close();
    if (opt.plot && opt.plot(dir, tag + ".gp"))
      md << "\n![data, model as given and new model](" << tag << ".png)\n";
  }
  md << "\nNamed effects: ";
  if (r.named.empty()) md << "none";
  for (const std::string& n : r.named) md << n << " ";
  md << "\n";
  if (!r.rounds.empty() && !r.rounds.back().ambiguous.empty()) {
    md << "\nAmbiguous (the data cannot tell them apart): ";
    for (const std::string& n : r.rounds.back().ambiguous) md << n << " ";
    md << "\n";
  }
}

}  // namespace modelGap
