#include "fit.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>
#include <nlopt.hpp>

#include "series.h"

namespace modelGap {

double bic(double chi2, int k, int n) { return chi2 + k * std::log(static_cast<double>(n)); }
double aic(double chi2, int k) { return chi2 + 2.0 * k; }

int bestFittingModel(const std::vector<double>& chi2, const std::vector<int>& k, int n) {
  int best = -1;
  for (size_t j = 0; j < chi2.size() && j < k.size(); ++j)
    if (n - k[j] > 0 && std::isfinite(chi2[j]) &&
        (best < 0 || chi2[j] / (n - k[j]) < chi2[best] / (n - k[best])))
      best = static_cast<int>(j);
  return best;
}

double overdispersion(const std::vector<double>& chi2, const std::vector<int>& k, int n,
                      double correlationTime) {
  const int j = bestFittingModel(chi2, k, n);
  return j < 0 ? 1.0 : std::max(1.0, correlationTime * chi2[j] / (n - k[j]));
}

Evaluation evaluate(const Observations& obs, const ModelFunction& model,
                    const std::vector<FreeParameter>& params, const std::vector<double>& values,
                    const ModelVariant& base, double maxOffset) {
  Evaluation e;
  ModelVariant v = base;
  for (size_t k = 0; k < params.size(); ++k) params[k].set(v, values[k]);
  try {
    e.series = model(v);
    const double step = 0.25 * medianInterval(obs.time);
    const OffsetFit f =
        fitOffset([&](double o) { return chiSquare(obs, e.series, o); }, maxOffset, step);
    e.chi2 = f.misfit;
    e.offset = f.offset;
    e.ok = std::isfinite(e.chi2);
    if (!e.ok) e.message = "the misfit is not finite";
  } catch (const std::exception& ex) {
    e.message = ex.what();
  }
  return e;
}

namespace {

std::vector<double> toValues(const std::vector<FreeParameter>& p, const std::vector<double>& u) {
  std::vector<double> x(p.size());
  for (size_t k = 0; k < p.size(); ++k) x[k] = p[k].fromUnit(std::min(1.0, std::max(0.0, u[k])));
  return x;
}

struct Objective {
  const Observations* obs;
  const ModelFunction* model;
  const std::vector<FreeParameter>* params;
  const ModelVariant* base;
  double maxOffset;
  double penalty;
  FitResult* best;
  double operator()(const std::vector<double>& u) {
    const Evaluation e = evaluate(*obs, *model, *params, toValues(*params, u), *base, maxOffset);
    ++best->evaluations;
    if (!e.ok) {
      ++best->failedEvaluations;
      return penalty;
    }
    if (!best->ok || e.chi2 < best->chi2) {
      best->ok = true;
      best->chi2 = e.chi2;
      best->offset = e.offset;
      best->values = toValues(*params, u);
      best->series = e.series;
    }
    return e.chi2;
  }
};

}  // namespace

FitResult fitParameters(const Observations& obs, const ModelFunction& model,
                        const std::vector<FreeParameter>& params, const std::vector<double>& start,
                        const ModelVariant& base, const FitOptions& opt) {
  FitResult r;
  const size_t k = params.size();
  std::vector<double> u0(k);
  for (size_t j = 0; j < k; ++j) u0[j] = params[j].toUnit(start[j]);

  // The starting point: it must run
  const Evaluation e0 = evaluate(obs, model, params, start, base, opt.maxOffset);
  r.evaluations = 1;
  if (!e0.ok) {
    r.failedEvaluations = 1;
    r.message = "the model run at the starting point failed: " + e0.message;
    return r;
  }
  r.ok = true;
  r.chi2 = r.startChi2 = e0.chi2;
  r.offset = e0.offset;
  r.values = start;
  r.series = e0.series;
  if (k == 0) {
    r.sigmas.clear();
    return r;
  }

  Objective f{&obs, &model, &params, &base, opt.maxOffset, 10.0 * e0.chi2 + 1.0, &r};
  nlopt::opt o(k == 1 ? nlopt::LN_BOBYQA : nlopt::LN_BOBYQA, static_cast<unsigned>(k));
  o.set_lower_bounds(std::vector<double>(k, 0.0));
  o.set_upper_bounds(std::vector<double>(k, 1.0));
  o.set_initial_step(opt.initialStep);
  o.set_xtol_abs(opt.tolerance);
  o.set_maxeval(opt.maxEvaluations);
  o.set_min_objective(
      [](const std::vector<double>& u, std::vector<double>&, void* d) {
        return (*static_cast<Objective*>(d))(u);
      },
      &f);
  // BOBYQA's trust region can collapse at a kink of the profiled misfit
  // (where the best offset meets its bracket or jumps between minima):
  // restart from the best point with the full initial step while that
  // still gains (at most 3 restarts, within maxEvaluations overall).
  double last = r.chi2;
  for (int restart = 0; restart < 4 && r.evaluations < opt.maxEvaluations; ++restart) {
    std::vector<double> u(k);
    for (size_t j = 0; j < k; ++j) u[j] = params[j].toUnit(r.values[j]);
    o.set_maxeval(opt.maxEvaluations - r.evaluations);
    double fmin = 0;
    try {
      o.optimize(u, fmin);
    } catch (const std::exception&) {
      // NLopt's roundoff-limited stop (or a forced one): the best point
      // seen is kept by the objective.
    }
    if (!(r.chi2 < last - 1e-3 * std::max(1.0, last)) && restart > 0) break;
    last = r.chi2;
  }

  r.sigmas.assign(k, std::numeric_limits<double>::infinity());
  if (opt.uncertainties) fitUncertainties(obs, model, params, base, opt, r);
  return r;
}

void fitUncertainties(const Observations& obs, const ModelFunction& model,
                      const std::vector<FreeParameter>& params, const ModelVariant& base,
                      const FitOptions& opt, FitResult& r) {
  const size_t k = params.size();
  r.sigmas.assign(k, std::numeric_limits<double>::infinity());
  r.correlations.clear();
  r.weakDirection.clear();
  r.weakSigma = std::numeric_limits<double>::infinity();
  if (!r.ok || k == 0) return;

  // Hessian in unit coordinates about the best point
  std::vector<double> ub(k);
  for (size_t j = 0; j < k; ++j) ub[j] = params[j].toUnit(r.values[j]);
  const double h = opt.hessianStep;
  std::vector<double> c = ub;
  for (size_t j = 0; j < k; ++j) c[j] = std::min(1.0 - h, std::max(h, ub[j]));
  auto chi = [&](std::vector<double> uu) {
    const Evaluation e = evaluate(obs, model, params, toValues(params, uu), base, opt.maxOffset);
    ++r.evaluations;
    if (!e.ok) ++r.failedEvaluations;
    return e.ok ? e.chi2 : std::numeric_limits<double>::quiet_NaN();
  };
  const double f0 = chi(c);
  Eigen::MatrixXd H(k, k);
  for (size_t a = 0; a < k; ++a) {
    std::vector<double> p = c, m = c;
    p[a] += h, m[a] -= h;
    H(a, a) = (chi(p) - 2 * f0 + chi(m)) / (h * h);
    for (size_t b = 0; b < a; ++b) {
      std::vector<double> pp = c, pm = c, mp = c, mm = c;
      pp[a] += h, pp[b] += h;
      pm[a] += h, pm[b] -= h;
      mp[a] -= h, mp[b] += h;
      mm[a] -= h, mm[b] -= h;
      H(a, b) = H(b, a) = (chi(pp) - chi(pm) - chi(mp) + chi(mm)) / (4 * h * h);
    }
  }
  if (!H.allFinite()) return;
  const int dof = std::max(1, obs.numSamples() - static_cast<int>(k) - 1);
  const double scale = std::max(1.0, opt.correlationTime * r.chi2 / dof);
  {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(H);  // ascending eigenvalues
    if (eig.info() == Eigen::Success) {
      const double l = eig.eigenvalues()(0);
      const Eigen::VectorXd v = eig.eigenvectors().col(0);
      Eigen::Index big = 0;
      v.cwiseAbs().maxCoeff(&big);
      const double sign = v(big) < 0 ? -1 : 1;  // its largest component positive
      r.weakDirection.assign(k, 0.0);
      for (size_t j = 0; j < k; ++j) r.weakDirection[j] = sign * v(j);
      r.weakSigma = l > 0 ? std::sqrt(2.0 * scale / l) : std::numeric_limits<double>::infinity();
    }
  }
  Eigen::LLT<Eigen::MatrixXd> llt(H);
  if (llt.info() != Eigen::Success) return;
  Eigen::MatrixXd C = 2.0 * llt.solve(Eigen::MatrixXd::Identity(k, k));
  r.correlations.assign(k * k, 0.0);
  for (size_t a = 0; a < k; ++a)
    for (size_t b = 0; b < k; ++b) r.correlations[a * k + b] = C(a, b) / std::sqrt(C(a, a) * C(b, b));
  for (size_t j = 0; j < k; ++j) {
    if (!(C(j, j) > 0)) continue;
    // dtheta/du at the fit
    const double du = 1e-4;
    const double uj = params[j].toUnit(r.values[j]);
    const double dtdu = (params[j].fromUnit(std::min(1.0, uj + du)) -
                         params[j].fromUnit(std::max(0.0, uj - du))) /
                        (std::min(1.0, uj + du) - std::max(0.0, uj - du));
    r.sigmas[j] = std::abs(dtdu) * std::sqrt(C(j, j) * scale);
  }
  return;
}

}  // namespace modelGap
