// The fits of the discrepancy workflow's candidates (candidateFit.h).
#include "candidateFit.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>

#include "series.h"
#include "spheroidDat.h"

namespace modelGap {
namespace detail {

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

// A fit on an upper bound of its effect (effects.h, widenUpperBoundsAt):
// the bound is doubled, the candidate's step made stable over the new
// bounds, and the fit continued from its result (with the correction
// there). Once only: twice the catalogue's range is as far as a candidate
// may go beyond it (further, a wrong candidate can run away absorbing a
// misfit that is not its own); a continuation that does not lower chi2 is
// dropped. Returns the widened bounds, "" if none.
std::string continueBeyondBounds(const Observations& obs, const Shells& shells,
                                 const ModelVariant& base, const std::vector<FreeParameter>& cal,
                                 const FitOptions& fo, int fineEvaluations, CandidateResult& c) {
  std::vector<FreeParameter> ps = c.parameters;
  const std::vector<std::string> w = widenUpperBoundsAt(ps, cal.size(), c.fit.values);
  if (w.empty()) return "";
  Effect e = c.effect;
  for (size_t k = 0; k < e.parameters.size(); ++k) e.parameters[k] = ps[cal.size() + k];
  Shells next = shells;
  next.coarse.timeStep = roundTimeStep(shells.coarse, base, cal, {e});
  if (next.corrected) next.fine.timeStep = roundTimeStep(shells.fine, base, cal, {e});
  Series corr = c.correction;
  if (next.corrected) {
    ModelVariant v = base;
    for (size_t k = 0; k < ps.size(); ++k) ps[k].set(v, c.fit.values[k]);
    try {
      corr = correctionAt(next.coarse, next.fine, v);
    } catch (const std::exception&) {
      return "";
    }
  }
  FitResult r = correctedFit(obs, next, ps, c.fit.values, base, fo, fineEvaluations, corr);
  if (!r.ok || !(r.chi2 < c.fit.chi2)) return "";
  r.evaluations += c.fit.evaluations + (next.corrected ? 2 : 0);
  r.failedEvaluations += c.fit.failedEvaluations;
  c.fit = r;
  c.parameters = ps;
  c.effect = e;
  c.correction = corr;
  std::string widened;
  for (const std::string& x : w) widened += (widened.empty() ? "" : ", ") + x;
  return widened;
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
  // The effect at its nominal strength: its signature, and a starting
  // point of the fit. The fit starts from the best of the effect off and
  // the effect at 0.4, 1 and 2.5 x its nominal value (those within its
  // bounds), so that neither a weak nor a strong effect is missed by a
  // local search from one point (multi-start over the strength range)
  std::vector<double> start = calValues, nominal = calValues;
  for (const FreeParameter& p : e.parameters) start.push_back(p.initial), nominal.push_back(p.nominal);
  const Evaluation en = evaluate(obs, model, c.parameters, nominal, base, fo.maxOffset);
  double best = calibrated.chi2;
  if (en.ok && en.chi2 < best) start = nominal, best = en.chi2;
  for (const double s : {0.4, 2.5}) {
    std::vector<double> x = calValues;
    bool inside = true;
    for (const FreeParameter& p : e.parameters) {
      x.push_back(s * p.nominal);
      inside = inside && x.back() >= p.lower && x.back() <= p.upper;
    }
    if (!inside) continue;
    const Evaluation ex = evaluate(obs, model, c.parameters, x, base, fo.maxOffset);
    if (ex.ok && ex.chi2 < best) start = x, best = ex.chi2;
  }
  c.fit = correctedFit(obs, own, c.parameters, start, base, fo, fineEvaluations, c.correction);
  if (!c.fit.ok) {
    c.status = "failed";
    c.message = c.fit.message;
    return c;
  }
  const std::string widened =
      opt.widenBounds ? continueBeyondBounds(obs, shells, base, cal, fo, fineEvaluations, c) : "";
  c.status = "ok";
  std::ostringstream m;
  if (c.fit.failedEvaluations > 0)
    m << c.fit.failedEvaluations << " of " << c.fit.evaluations << " runs failed";
  if (!widened.empty()) m << (m.str().empty() ? "" : "; ") << "upper bound widened: " << widened;
  c.message = m.str();
  if (en.ok) c.signatureCorrelation = signatureCorrelation(obs, calibrated.series, en.series, calibrated.offset);
  return c;
}

ModelFunction candidateSurrogate(const CompressionSetup& roundSetup, const ModelVariant& base,
                                 const std::vector<FreeParameter>& cal, const CandidateResult& c,
                                 bool corrected) {
  auto own = std::make_shared<CompressionSetup>(roundSetup);
  own->timeStep = roundTimeStep(roundSetup, base, cal, {c.effect});
  // The profile and the curvature move every parameter at once: the step
  // must also be stable with all of them at their stiffest bounds together
  // (roundTimeStep takes one bound at a time, as a fit mostly moves one)
  ModelVariant corner = base;
  for (const FreeParameter& p : c.parameters) {
    double stiffest = p.lower, dtMin = std::numeric_limits<double>::infinity();
    for (double x : {p.lower, p.upper}) {
      ModelVariant v = base;
      p.set(v, x);
      try {
        const double dt = stableTimeStep(roundSetup, v);
        if (dt < dtMin) dtMin = dt, stiffest = x;
      } catch (const std::exception&) {
      }
    }
    p.set(corner, stiffest);
  }
  try {
    own->timeStep = std::min(own->timeStep, stableTimeStep(roundSetup, corner));
  } catch (const std::exception&) {
    // a corner that cannot be built: the round's step stands
  }
  auto correction = corrected ? std::make_shared<Series>(c.correction) : nullptr;
  return [own, correction](const ModelVariant& v) {
    return applyCorrection(simulateCompression(*own, v), correction.get());
  };
}

void strengthIntervals(const Observations& obs, const Shells& shells, const ModelVariant& base,
                       const std::vector<FreeParameter>& cal, double overdispersion,
                       const WorkflowOptions& opt, CandidateResult& c) {
  if (c.status != "ok" || c.effect.type == "fluidForces") return;
  const ModelFunction m = candidateSurrogate(shells.coarse, base, cal, c, shells.corrected);
  ProfileOptions po = opt.profile;
  po.maxOffset = opt.fit.maxOffset;
  // the shell's share: the same fit on the coarse shell alone
  FitResult coarse;
  if (shells.corrected) {
    FitOptions fo = opt.fit;
    fo.uncertainties = false;
    coarse = fitParameters(obs, candidateSurrogate(shells.coarse, base, cal, c, false), c.parameters,
                           c.fit.values, base, fo);
  }
  for (size_t k = cal.size(); k < c.parameters.size(); ++k) {
    c.intervals.push_back(profileInterval(obs, m, c.parameters, c.fit.values, k, base, overdispersion, po,
                                          opt.threads));
    ProfileInterval& p = c.intervals.back();
    if (coarse.ok) widen(p, c.parameters[k], std::abs(coarse.values[k] - c.fit.values[k]));
    if (opt.verbose)
      std::cout << "modelGap: " << c.parameters[k].name << " profile-likelihood interval " << describe(p) << " ("
                << p.runs << " runs; the profile's " << p.profileLower << " to " << p.profileUpper
                << ", widened by the shell's share " << p.modelError << ")" << std::endl;
  }
}

DesignResult separatingMeasurement(const Observations& obs, const Shells& shells,
                                   const ModelVariant& base, const CandidateResult& a,
                                   const CandidateResult& b, double overdispersion,
                                   const WorkflowOptions& opt) {
  if (a.status != "ok" || b.status != "ok" || a.effect.type == "fluidForces" ||
      b.effect.type == "fluidForces")
    return {};
  auto atFit = [&](const CandidateResult& c) {
    ModelVariant v = base;
    for (size_t k = 0; k < c.parameters.size() && k < c.fit.values.size(); ++k)
      c.parameters[k].set(v, c.fit.values[k]);
    return v;
  };
  const DesignResult d = designExperiment(a.effect.name, atFit(a), b.effect.name, atFit(b),
                                          shells.corrected ? shells.fine : shells.coarse, obs,
                                          overdispersion, opt.fit.maxOffset, opt.threads);
  if (opt.verbose && d.best >= 0)
    std::cout << "modelGap: the measurement that would separate " << d.a << " and " << d.b << ": "
              << d.rows[d.best].experiment << " (expected dBIC " << d.rows[d.best].expectedDeltaBic
              << ", as measured " << d.rows[0].expectedDeltaBic << ")" << std::endl;
  return d;
}

}  // namespace detail
}  // namespace modelGap
