#include "workflow.h"
#include "decision.h"
#include "candidateFit.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include "series.h"
#include "spheroidDat.h"

namespace modelGap {

double overallGap(const std::vector<WindowStats>& w) {
  double s = 0;
  int n = 0;
  for (const WindowStats& x : w)
    if (x.phase == "all") s += x.gap * x.gap, ++n;
  return n ? std::sqrt(s / n) : 0.0;
}

double overallRmse(const std::vector<WindowStats>& w) {
  double s = 0;
  int n = 0;
  for (const WindowStats& x : w)
    if (x.phase == "all") s += x.rmse * x.rmse, ++n;
  return n ? std::sqrt(s / n) : 0.0;
}

Series applyCorrection(Series s, const Series* corr) {
  if (!corr) return s;
  for (size_t c = 0; c < s.names.size(); ++c) {
    const int k = corr->find(s.names[c]);
    if (k < 0) continue;
    const std::vector<double> d = resample(corr->time, corr->values[k], s.time);
    for (size_t i = 0; i < s.time.size(); ++i) s.values[c][i] += d[i];
  }
  return s;
}

using namespace detail;

WorkflowResult runWorkflow(const Observations& obsIn, const CompressionSetup& setupIn,
                           const WorkflowOptions& opt) {
  WorkflowResult res;
  res.observations = obsIn;
  Observations& obs = res.observations;
  res.sigmaNoise = obs.sigma;
  res.sigmaModel.assign(obs.sigma.size(), 0.0);
  // Discretisation correction (workflow.h): its RMS at the model as given
  Shells shells0;
  shells0.coarse = setupIn;
  shells0.fine = setupIn;
  shells0.corrected = opt.modelErrorVertices > 0;
  shells0.fine.physical.numVertices = opt.modelErrorVertices;
  if (shells0.corrected) {
    CompressionSetup coarse = setupIn, fine = shells0.fine;
    coarse.timeStep = roundTimeStep(setupIn, ModelVariant{}, opt.calibration, {});
    fine.timeStep = roundTimeStep(shells0.fine, ModelVariant{}, opt.calibration, {});
    const Series corr = correctionAt(coarse, fine, ModelVariant{});
    for (size_t c = 0; c < corr.names.size(); ++c) {
      double ss = 0;
      for (double d : corr.values[c]) ss += d * d;
      const int o = std::find(obs.names.begin(), obs.names.end(), corr.names[c]) - obs.names.begin();
      if (o < static_cast<int>(obs.names.size())) res.sigmaModel[o] = std::sqrt(ss / corr.time.size());
    }
    if (opt.verbose)
      std::cout << "modelGap: discretisation correction (" << setupIn.physical.numVertices << " -> "
                << opt.modelErrorVertices << " vertices), RMS on " << obs.names[0] << ": "
                << res.sigmaModel[0] << " (noise " << res.sigmaNoise[0] << ")" << std::endl;
  }
  res.numSamples = obs.numSamples();
  const int n = res.numSamples;

  ModelVariant base;
  std::vector<FreeParameter> cal = opt.calibration;
  std::vector<double> calValues;
  for (const FreeParameter& p : cal) calValues.push_back(p.initial);
  std::vector<Effect> catalogue = opt.catalogue;
  std::vector<std::string> baseEffects;

  for (int round = 0; round < opt.maxEffects; ++round) {
    const auto wall0 = std::chrono::steady_clock::now();
    RoundResult rr;
    rr.base = base;
    rr.baseEffects = baseEffects;
    Shells shells = shells0;
    shells.coarse.timeStep = roundTimeStep(setupIn, base, cal, {});
    if (shells.corrected) shells.fine.timeStep = roundTimeStep(shells0.fine, base, cal, {});
    const CompressionSetup& setup = shells.coarse;
    rr.timeStep = setup.timeStep;

    // The model as given (the correction there makes it the fine shell's),
    // and recalibrated (surrogate search, then the fine shell: correctedFit)
    ModelVariant given = base;
    for (size_t k = 0; k < cal.size(); ++k) cal[k].set(given, calValues[k]);
    Series corrGiven;
    if (shells.corrected) corrGiven = correctionAt(shells.coarse, shells.fine, given);
    {
      const Series* cg = shells.corrected ? &corrGiven : nullptr;
      const ModelFunction model = [&setup, cg](const ModelVariant& v) {
        return applyCorrection(simulateCompression(setup, v), cg);
      };
      FitOptions noFit = opt.fit;
      noFit.maxEvaluations = 0;
      rr.original = fitParameters(obs, model, {}, {}, given, noFit);
    }
    if (!rr.original.ok) throw std::runtime_error("the model as given does not run: " + rr.original.message);
    Series corrCalibrated = corrGiven;
    rr.calibrated = correctedFit(obs, shells, cal, calValues, base, opt.fit, opt.fineEvaluations,
                                 corrCalibrated);
    if (!rr.calibrated.ok) throw std::runtime_error("recalibration failed: " + rr.calibrated.message);
    rr.kCalibrated = static_cast<int>(cal.size()) + 1;
    rr.bicCalibrated = bic(rr.calibrated.chi2, rr.kCalibrated, n);
    rr.aicCalibrated = aic(rr.calibrated.chi2, rr.kCalibrated);
    rr.phases = opt.phases.empty() ? phasesFromSchedule(setup.schedule, rr.calibrated.offset) : opt.phases;
    rr.gapOriginal = analyseGap(obs, rr.original.series, rr.original.offset, rr.phases);
    rr.gapCalibrated = analyseGap(obs, rr.calibrated.series, rr.calibrated.offset, rr.phases);
    for (const WindowStats& w : rr.gapCalibrated)
      if (w.phase != "all" && w.significant) rr.gapSignificant = true;
    if (opt.verbose)
      std::cout << "modelGap: round " << round + 1 << ": chi2 as given " << rr.original.chi2
                << ", recalibrated " << rr.calibrated.chi2 << " (n = " << n << ")" << std::endl;

    // Candidates, concurrently
    rr.ranking.resize(catalogue.size());
    std::atomic<size_t> next{0};
    std::mutex io;
    auto worker = [&]() {
      for (size_t j = next++; j < catalogue.size(); j = next++) {
        FitOptions fo = opt.fit;
        fo.uncertainties = false;  // for the leaders only, below
        rr.ranking[j] = runCandidate(obs, shells, base, cal, rr.calibrated.values, catalogue[j],
                                     rr.calibrated, fo, corrCalibrated, opt.fineEvaluations, opt);
        const CandidateResult& c = rr.ranking[j];
        if (opt.verbose) {
          std::lock_guard<std::mutex> lock(io);
          std::cout << "modelGap:   " << c.effect.name << ": " << c.status;
          if (c.status == "ok") std::cout << ", chi2 " << c.fit.chi2 << ", " << c.fit.evaluations << " runs";
          if (!c.message.empty()) std::cout << " (" << c.message << ")";
          std::cout << std::endl;
        }
      }
    };
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(1, opt.threads); ++t) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
    // Scores, with the overdispersion of the best-fitting model (fit.h)
    {
      std::vector<double> chi2{rr.calibrated.chi2};
      std::vector<int> ks{rr.kCalibrated};
      std::vector<const FitResult*> fits{&rr.calibrated};
      for (const CandidateResult& c : rr.ranking)
        if (c.status == "ok") chi2.push_back(c.fit.chi2), ks.push_back(c.k), fits.push_back(&c.fit);
      const int bestFit = bestFittingModel(chi2, ks, n);
      if (bestFit >= 0)
        rr.correlationTime = residualCorrelationTime(obs, fits[bestFit]->series, fits[bestFit]->offset);
      rr.overdispersion = overdispersion(chi2, ks, n, rr.correlationTime);
      // the recalibration's uncertainties, computed before tau was known,
      // on the same scale as the candidates' (fit.h)
      {
        const double perDof = rr.calibrated.chi2 / std::max(1, n - rr.kCalibrated);
        const double rescale = std::sqrt(std::max(1.0, rr.correlationTime * perDof) / std::max(1.0, perDof));
        for (double& s : rr.calibrated.sigmas) s *= rescale;
      }
      const double q = rr.overdispersion;
      rr.bicCalibrated = bic(rr.calibrated.chi2 / q, rr.kCalibrated, n);
      rr.aicCalibrated = aic(rr.calibrated.chi2 / q, rr.kCalibrated);
      for (CandidateResult& c : rr.ranking) {
        if (c.status != "ok") continue;
        c.bic = bic(c.fit.chi2 / q, c.k, n);
        c.aic = aic(c.fit.chi2 / q, c.k);
        c.deltaBic = rr.bicCalibrated - c.bic;
        c.deltaAic = rr.aicCalibrated - c.aic;
      }
      if (opt.verbose) {
        std::cout << "modelGap: overdispersion c = " << q << " (the best model's chi2/dof x its residual's correlation time "
                  << rr.correlationTime << ", at least 1)";
        for (const CandidateResult& c : rr.ranking)
          if (c.status == "ok") std::cout << "; " << c.effect.name << " dBIC " << c.deltaBic;
        std::cout << std::endl;
      }
    }
    std::stable_sort(rr.ranking.begin(), rr.ranking.end(), [](const CandidateResult& a, const CandidateResult& b) {
      const bool oa = a.status == "ok", ob = b.status == "ok";
      if (oa != ob) return oa;
      return oa && a.deltaBic > b.deltaBic;
    });

    // Uncertainties of the two leaders (the Hessian costs 2k^2 runs)
    {
      std::vector<std::thread> up;
      for (size_t j = 0; j < rr.ranking.size() && j < 2; ++j) {
        CandidateResult& c = rr.ranking[j];
        if (c.status != "ok" || c.parameters.empty() || c.effect.type == "fluidForces") continue;
        up.emplace_back([&, j]() {
          CandidateResult& cj = rr.ranking[j];
          const ModelFunction m = candidateSurrogate(setup, base, cal, cj, shells.corrected);
          FitOptions fo = opt.fit;
          fo.correlationTime = rr.correlationTime;
          fitUncertainties(obs, m, cj.parameters, base, fo, cj.fit);
        });
      }
      for (std::thread& t : up) t.join();
    }

    const bool bestOk = !rr.ranking.empty() && rr.ranking[0].status == "ok";
    rr.gapBest = bestOk ? analyseGap(obs, rr.ranking[0].fit.series, rr.ranking[0].fit.offset, rr.phases)
                        : rr.gapCalibrated;
    rr.gapLeft.calibrated = overallGap(rr.gapCalibrated);
    rr.gapLeft.left = overallGap(rr.gapBest);
    rr.gapLeft.floor = shells.corrected ? resolutionFloor(obs, corrCalibrated, rr.calibrated.offset) : 0.0;
    const RoundDecision decision =
        decideRound(rr.ranking, opt.bicThreshold, rr.gapSignificant, rr.gapLeft);
    rr.unexplained = decision.unexplained;
    if (rr.unexplained)
      rr.gapShape = describeGap(obs, rr.gapBest, rr.calibrated.series, rr.calibrated.offset, setup.schedule);
    rr.named = decision.named;
    for (int j : decision.ambiguous) rr.ambiguous.push_back(rr.ranking[j].effect.name);
    rr.gapAfter = rr.named >= 0 ? rr.gapBest : rr.gapCalibrated;  // the named one is ranking[0]
    rr.verdict = decision.verdict;
    if ((!rr.ambiguous.empty() || opt.designAlways) && rr.ranking.size() > 1)
      rr.design = separatingMeasurement(obs, shells, base, rr.ranking[0], rr.ranking[1], rr.overdispersion, opt);
    if (rr.named >= 0 && opt.intervals)
      strengthIntervals(obs, shells, base, cal, rr.overdispersion, opt, rr.ranking[rr.named]);
    rr.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (opt.verbose) std::cout << "modelGap: " << rr.verdict << std::endl;
    const int named = rr.named;
    res.rounds.push_back(rr);
    if (named < 0) break;

    // The named effect joins the model for the next round
    const CandidateResult& c = res.rounds.back().ranking[0];
    res.named.push_back(c.effect.name);
    baseEffects.push_back(c.effect.name);
    if (c.effect.type == "fluidForces") break;  // the next round would need the flow model
    for (size_t k = 0; k < c.effect.parameters.size(); ++k)
      c.effect.parameters[k].set(base, c.fit.values[cal.size() + k]);
    calValues.assign(c.fit.values.begin(), c.fit.values.begin() + cal.size());
    catalogue.erase(std::remove_if(catalogue.begin(), catalogue.end(),
                                   [&](const Effect& e) { return e.name == c.effect.name; }),
                    catalogue.end());
  }
  return res;
}

std::string summary(const WorkflowResult& r) {
  std::ostringstream o;
  for (size_t i = 0; i < r.rounds.size(); ++i) {
    const RoundResult& rr = r.rounds[i];
    o << "round " << i + 1 << " (" << rr.wallSeconds << " s): " << rr.verdict << "\n";
    if (rr.unexplained) {
      o << "  unexplained gap: " << rr.gapShape.hint << "\n  residual terms (SINDy, R^2 "
        << rr.gapShape.explained << "):";
      for (const ResidualTerm& t : rr.gapShape.terms)
        o << " " << t.time << " x " << t.pattern << " " << t.share;
      o << "\n";
    }
    if (rr.design.best >= 0) {
      o << "  to separate " << rr.design.a << " and " << rr.design.b << ", expected dBIC per experiment:";
      for (const DesignRow& d : rr.design.rows)
        o << " " << d.experiment << " " << (d.ok ? std::to_string(d.expectedDeltaBic) : "failed");
      o << "; best " << rr.design.rows[rr.design.best].experiment << "\n";
    }
    o << "  gap (RMSE beyond noise, mean over observables): as given " << overallGap(rr.gapOriginal)
      << ", recalibrated " << overallGap(rr.gapCalibrated) << ", after " << overallGap(rr.gapAfter) << "\n";
    for (const CandidateResult& c : rr.ranking) {
      o << "  " << c.effect.name << ": " << c.status;
      if (c.status == "ok") {
        o << "  dBIC " << c.deltaBic << "  dAIC " << c.deltaAic << "  corr " << c.signatureCorrelation;
        for (size_t k = 0; k < c.parameters.size() && k < c.fit.values.size(); ++k)
          o << "  " << c.parameters[k].name << " = " << c.fit.values[k] << " +- "
            << (k < c.fit.sigmas.size() ? c.fit.sigmas[k] : 0.0);
        for (const ProfileInterval& p : c.intervals)
          o << "  " << p.parameter << " in " << describe(p);
        if (!c.fit.correlations.empty() && c.parameters.size() > 1)
          o << "  correlation " << c.fit.correlations[1];
      } else {
        o << " (" << c.message << ")";
      }
      o << "\n";
    }
  }
  return o.str();
}

}  // namespace modelGap
