#include "workflow.h"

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

namespace {

double roundTimeStep(const CompressionSetup& setup, const ModelVariant& base,
                     const std::vector<FreeParameter>& cal, const std::vector<Effect>& cat) {
  double dt = stableTimeStep(setup, base);
  auto corners = [&](std::vector<FreeParameter> ps) {
    for (const FreeParameter& p : ps)
      for (double x : {p.lower, p.upper}) {
        ModelVariant v = base;
        p.set(v, x);
        try {
          dt = std::min(dt, stableTimeStep(setup, v));
        } catch (const std::exception&) {
          // a corner that cannot be built is reported by its own fit
        }
      }
  };
  corners(cal);
  for (const Effect& e : cat) corners(e.parameters);
  return dt;
}

// The discretisation correction at a variant (workflow.h): d = m_fine -
// m_coarse on the coarse run's time base.
Series correctionAt(const CompressionSetup& coarse, const CompressionSetup& fine,
                    const ModelVariant& v) {
  const Series sc = simulateCompression(coarse, v);
  const Series sf = simulateCompression(fine, v);
  Series d = sc;
  for (size_t c = 0; c < sc.names.size(); ++c) {
    const std::vector<double> yf = resample(sf.time, sf.values[sf.find(sc.names[c])], sc.time);
    for (size_t i = 0; i < sc.time.size(); ++i) d.values[c][i] = yf[i] - sc.values[c][i];
  }
  return d;
}

// The two shells of a fit: the coarse one (the surrogate the optimiser
// calls) and, with a correction, the fine one; each with the smallest
// stable step over the fit's parameters at their bounds.
struct Shells {
  CompressionSetup coarse, fine;
  bool corrected = false;
};

// A fit on the two shells (workflow.h): the coarse shell + the correction
// at the start point is the optimiser's surrogate (fitOptions
// maxEvaluations runs); from its optimum the FINE shell itself is fitted
// (fineEvaluations runs, a smaller first step), and its chi2, offset and
// series are the result: every model is scored on the fine shell. The
// uncertainties are those of the surrogate with the correction updated at
// the result. `corr` is the correction at the start on entry, at the
// result on return. Without a correction: the plain fit on `coarse`.
FitResult correctedFit(const Observations& obs, const Shells& sh,
                       const std::vector<FreeParameter>& params, const std::vector<double>& start,
                       const ModelVariant& base, const FitOptions& fo, int fineEvaluations,
                       Series& corr) {
  auto surrogate = [&sh](const Series* d) -> ModelFunction {
    const CompressionSetup* cs = &sh.coarse;
    return [cs, d](const ModelVariant& v) { return applyCorrection(simulateCompression(*cs, v), d); };
  };
  if (!sh.corrected) return fitParameters(obs, surrogate(nullptr), params, start, base, fo);
  FitOptions f1 = fo;
  f1.uncertainties = false;  // at the final correction, below
  FitResult r = fitParameters(obs, surrogate(&corr), params, start, base, f1);
  if (!r.ok) return r;
  const CompressionSetup* fs = &sh.fine;
  const ModelFunction fine = [fs](const ModelVariant& v) { return simulateCompression(*fs, v); };
  FitOptions f2 = fo;
  f2.uncertainties = false;
  f2.maxEvaluations = params.empty() ? 0 : fineEvaluations;
  f2.initialStep = fo.fineInitialStep;
  // The fine stage starts from the surrogate's optimum unless the fine shell
  // is worse there than at the start (where the surrogate IS the fine shell:
  // the correction was computed there), so that a candidate never scores
  // worse than the model it extends
  std::vector<double> fineStart = r.values;
  int extra = 0;
  if (!params.empty() && f2.maxEvaluations > 0) {
    const Evaluation a = evaluate(obs, fine, params, r.values, base, fo.maxOffset);
    ++extra;
    if (!a.ok || r.startChi2 < a.chi2) fineStart = start;
  }
  const FitResult rf = fitParameters(obs, fine, params, fineStart, base, f2);
  if (!rf.ok) {
    r.ok = false;
    r.message = "the fine shell at the surrogate's fit: " + rf.message;
    return r;
  }
  const int evaluations = r.evaluations + rf.evaluations + extra;
  const int failed = r.failedEvaluations + rf.failedEvaluations;
  r = rf;
  r.evaluations = evaluations, r.failedEvaluations = failed;
  r.sigmas.assign(params.size(), std::numeric_limits<double>::infinity());
  ModelVariant v = base;
  for (size_t k = 0; k < params.size(); ++k) params[k].set(v, r.values[k]);
  try {
    corr = correctionAt(sh.coarse, sh.fine, v);
  } catch (const std::exception& ex) {
    return r;  // no uncertainties
  }
  r.evaluations += 2;
  if (fo.uncertainties) fitUncertainties(obs, surrogate(&corr), params, base, fo, r);
  return r;
}

// Residual-signature correlation (workflow.h)
double signatureCorrelation(const Observations& obs, const Series& base, const Series& nominal,
                            double offset) {
  const auto mb = modelAtData(obs, base, offset);
  const auto mn = modelAtData(obs, nominal, offset);
  std::vector<double> r, s;
  for (size_t c = 0; c < obs.names.size(); ++c)
    for (size_t i = 0; i < obs.time.size(); ++i) {
      r.push_back((obs.values[c][i] - mb[c][i]) / obs.sigma[c]);
      s.push_back((mn[c][i] - mb[c][i]) / obs.sigma[c]);
    }
  return correlation(r, s);
}

CandidateResult runCandidate(const Observations& obs, const Shells& shells,
                             const ModelVariant& base, const std::vector<FreeParameter>& cal,
                             const std::vector<double>& calValues, const Effect& e,
                             const FitResult& calibrated, const FitOptions& fo,
                             const Series& calibratedCorrection, int fineEvaluations,
                             const WorkflowOptions& opt) {
  const CompressionSetup& setup = shells.coarse;
  CandidateResult c;
  c.effect = e;
  c.parameters = cal;
  for (const FreeParameter& p : e.parameters) c.parameters.push_back(p);
  c.k = static_cast<int>(c.parameters.size()) + 1;
  if (e.type == "fluidForces") {
    c.k = 1;  // the flow case as it is, offset only
    if (e.caseDir.empty()) {
      c.status = "unavailable";
      c.message = "no flow case given (entry case): the coupled solver spheroidFoam runs it";
      return c;
    }
    const std::string dat = e.caseDir + "/postProcessing/spheroid/0/spheroid.dat";
    if (!e.command.empty() && opt.runFlowCase) {
      if (!opt.runFlowCase(e.caseDir, e.command)) {
        c.status = "failed";
        c.message = "the flow case failed: '" + e.command + "' in " + e.caseDir +
                    " (see its log.modelGap)";
        return c;
      }
    }
    try {
      const Series s = readSpheroidDat(dat);
      const Evaluation ev = evaluate(obs, [&](const ModelVariant&) { return s; }, {}, {}, base,
                                     fo.maxOffset);
      if (!ev.ok) throw std::runtime_error(ev.message);
      c.fit.ok = true;
      c.fit.chi2 = ev.chi2;
      c.fit.offset = ev.offset;
      c.fit.series = ev.series;
      c.fit.evaluations = 1;
      c.status = "ok";
      c.signatureCorrelation = signatureCorrelation(obs, calibrated.series, s, calibrated.offset);
    } catch (const std::exception& ex) {
      c.status = e.command.empty() ? "unavailable" : "failed";
      c.message = std::string("flow case result not readable: ") + ex.what();
    }
    return c;
  }
  if (e.needsCore && !setup.physical.hasCore) {
    c.status = "unavailable";
    c.message = "the model has no core (core { enabled true; } is needed for this effect)";
    return c;
  }
  // This candidate's own fixed step (the smallest stable one over its bounds)
  Shells own = shells;
  own.coarse.timeStep = roundTimeStep(shells.coarse, base, cal, {e});
  if (own.corrected) own.fine.timeStep = roundTimeStep(shells.fine, base, cal, {e});
  // The correction at the start of the fit (the recalibrated model, effect
  // off), with this candidate's steps
  c.correction = calibratedCorrection;
  if (own.corrected) {
    ModelVariant v0 = base;
    for (size_t k = 0; k < cal.size(); ++k) cal[k].set(v0, calValues[k]);
    try {
      c.correction = correctionAt(own.coarse, own.fine, v0);
    } catch (const std::exception& ex) {
      c.status = "failed";
      c.message = std::string("the correction run failed: ") + ex.what();
      return c;
    }
  }
  const Series* corr = own.corrected ? &c.correction : nullptr;
  const ModelFunction model = [&own, corr](const ModelVariant& v) {
    return applyCorrection(simulateCompression(own.coarse, v), corr);
  };
  // The effect at its nominal strength: its signature, and the second of
  // two starting points of the fit (the better one is used), so that a
  // strong effect is not missed by a local search from "off"
  std::vector<double> start = calValues, nominal = calValues;
  for (const FreeParameter& p : e.parameters) start.push_back(p.initial), nominal.push_back(p.nominal);
  const Evaluation en = evaluate(obs, model, c.parameters, nominal, base, fo.maxOffset);
  if (en.ok && en.chi2 < calibrated.chi2) start = nominal;
  c.fit = correctedFit(obs, own, c.parameters, start, base, fo, fineEvaluations, c.correction);
  if (!c.fit.ok) {
    c.status = "failed";
    c.message = c.fit.message;
    return c;
  }
  c.status = "ok";
  if (c.fit.failedEvaluations > 0) {
    std::ostringstream m;
    m << c.fit.failedEvaluations << " of " << c.fit.evaluations << " runs failed";
    c.message = m.str();
  }
  if (en.ok) c.signatureCorrelation = signatureCorrelation(obs, calibrated.series, en.series, calibrated.offset);
  return c;
}

}  // namespace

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
          CompressionSetup own = setup;
          own.timeStep = roundTimeStep(setup, base, cal, {cj.effect});
          const Series* correction = shells.corrected ? &cj.correction : nullptr;
          const ModelFunction m = [&own, correction](const ModelVariant& v) {
            return applyCorrection(simulateCompression(own, v), correction);
          };
          FitOptions fo = opt.fit;
          fo.correlationTime = rr.correlationTime;
          fitUncertainties(obs, m, cj.parameters, base, fo, cj.fit);
        });
      }
      for (std::thread& t : up) t.join();
    }

    const bool best = !rr.ranking.empty() && rr.ranking[0].status == "ok";
    std::ostringstream v;
    if (best && rr.ranking[0].deltaBic > opt.bicThreshold && rr.gapSignificant) {
      rr.named = 0;
      const CandidateResult& c = rr.ranking[0];
      v << "missing effect: " << c.effect.name << " (dBIC " << c.deltaBic << " > " << opt.bicThreshold << ")";
      if (rr.ranking.size() > 1 && rr.ranking[1].status == "ok")
        v << "; runner-up " << rr.ranking[1].effect.name << " behind by "
          << c.deltaBic - rr.ranking[1].deltaBic;
      rr.gapAfter = analyseGap(obs, c.fit.series, c.fit.offset, rr.phases);
    } else {
      v << "no significant missing effect";
      if (!rr.gapSignificant) v << " (the recalibrated model agrees with the data within the noise)";
      else if (best) v << " (best " << rr.ranking[0].effect.name << ", dBIC " << rr.ranking[0].deltaBic
                       << " <= " << opt.bicThreshold << ")";
      rr.gapAfter = rr.gapCalibrated;
    }
    rr.verdict = v.str();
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
    o << "  gap (RMSE beyond noise, mean over observables): as given " << overallGap(rr.gapOriginal)
      << ", recalibrated " << overallGap(rr.gapCalibrated) << ", after " << overallGap(rr.gapAfter) << "\n";
    for (const CandidateResult& c : rr.ranking) {
      o << "  " << c.effect.name << ": " << c.status;
      if (c.status == "ok") {
        o << "  dBIC " << c.deltaBic << "  dAIC " << c.deltaAic << "  corr " << c.signatureCorrelation;
        for (size_t k = 0; k < c.parameters.size() && k < c.fit.values.size(); ++k)
          o << "  " << c.parameters[k].name << " = " << c.fit.values[k] << " +- "
            << (k < c.fit.sigmas.size() ? c.fit.sigmas[k] : 0.0);
      } else {
        o << " (" << c.message << ")";
      }
      o << "\n";
    }
  }
  return o.str();
}

}  // namespace modelGap
