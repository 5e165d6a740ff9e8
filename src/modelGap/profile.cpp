// Profile-likelihood intervals (profile.h).
#include "profile.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace modelGap {

namespace {

struct ProfileContext {
  const Observations* obs;
  const ModelFunction* model;
  const std::vector<FreeParameter>* params;
  size_t j;
  const ModelVariant* base;
  const ProfileOptions* opt;
  std::vector<FreeParameter> others;  // params without j
};

// PL at params[j] = x: the others refitted from `start` (updated to their
// optimum when the point runs)
ProfilePoint profilePoint(const ProfileContext& cx, double x, std::vector<double>& start, int& runs) {
  ModelVariant b = *cx.base;
  (*cx.params)[cx.j].set(b, x);
  FitOptions fo;
  fo.maxOffset = cx.opt->maxOffset;
  fo.maxEvaluations = cx.opt->evaluations;
  fo.uncertainties = false;
  fo.tolerance = cx.opt->tolerance;
  const FitResult r = fitParameters(*cx.obs, *cx.model, cx.others, start, b, fo);
  runs += r.evaluations;
  ProfilePoint p;
  p.value = x;
  p.ok = r.ok;
  p.chi2 = r.chi2;
  if (r.ok) start = r.values;
  return p;
}

// One side (dir = -1 or +1) of the fit at unit coordinate u0: doubling
// steps until the rise exceeds `level` or the bound, then the bracket is
// narrowed by interpolation in the root of the rise (linear in the
// parameter for a quadratic profile), kept inside its middle 80 %
std::vector<ProfilePoint> walk(const ProfileContext& cx, double u0, std::vector<double> others,
                               double chi0, double level, int dir, int& runs) {
  const FreeParameter& p = (*cx.params)[cx.j];
  std::vector<ProfilePoint> pts;
  double dIn = 0, rIn = 0, d = cx.opt->firstStep;
  for (;;) {
    double u = u0 + dir * d;
    const bool atBound = u <= 0 || u >= 1;
    u = std::min(1.0, std::max(0.0, u));
    d = std::abs(u - u0);
    if (d < 1e-12) break;  // the fit is at this bound
    std::vector<double> s = others;
    const ProfilePoint pt = profilePoint(cx, p.fromUnit(u), s, runs);
    pts.push_back(pt);
    if (!pt.ok) break;  // a failed run ends the side (open there)
    if (pt.chi2 - chi0 <= level) {
      if (atBound) break;
      dIn = d, rIn = std::max(0.0, pt.chi2 - chi0), others = s;
      d *= 2;
      continue;
    }
    double dOut = d, rOut = pt.chi2 - chi0;
    for (int b = 0; b < cx.opt->bisections; ++b) {
      const double w = (std::sqrt(level) - std::sqrt(rIn)) / (std::sqrt(rOut) - std::sqrt(rIn));
      const double dm = dIn + std::min(0.9, std::max(0.1, w)) * (dOut - dIn);
      std::vector<double> sm = others;
      const ProfilePoint pm = profilePoint(cx, p.fromUnit(u0 + dir * dm), sm, runs);
      pts.push_back(pm);
      if (!pm.ok) break;
      if (pm.chi2 - chi0 > level)
        dOut = dm, rOut = pm.chi2 - chi0;
      else
        dIn = dm, rIn = std::max(0.0, pm.chi2 - chi0), others = sm;
    }
    break;
  }
  return pts;
}

}  // namespace

ProfileInterval profileInterval(const Observations& obs, const ModelFunction& model,
                                const std::vector<FreeParameter>& params,
                                const std::vector<double>& values, size_t j,
                                const ModelVariant& base, double overdispersion,
                                const ProfileOptions& opt, int threads) {
  ProfileInterval r;
  if (j >= params.size() || values.size() != params.size()) {
    r.message = "no such parameter";
    return r;
  }
  const FreeParameter& p = params[j];
  r.parameter = p.name, r.unit = p.unit;
  const double c = std::max(1.0, overdispersion);
  r.level = opt.quantile * c;
  r.confidence = std::erf(std::sqrt(0.5 * opt.quantile));

  ProfileContext cx{&obs, &model, &params, j, &base, &opt, {}};
  std::vector<double> others;
  for (size_t k = 0; k < params.size(); ++k)
    if (k != j) cx.others.push_back(params[k]), others.push_back(values[k]);

  // The fit itself, on this model
  ProfilePoint fit;
  {
    const Evaluation e = evaluate(obs, model, params, values, base, opt.maxOffset);
    r.runs = 1;
    if (!e.ok) {
      r.message = "the model at the fit does not run: " + e.message;
      return r;
    }
    fit.value = values[j], fit.chi2 = e.chi2, fit.ok = true;
  }
  const double u0 = p.toUnit(values[j]);
  int runsLow = 0, runsHigh = 0;
  std::vector<ProfilePoint> low, high;
  auto lowSide = [&]() { low = walk(cx, u0, others, fit.chi2, r.level, -1, runsLow); };
  auto highSide = [&]() { high = walk(cx, u0, others, fit.chi2, r.level, +1, runsHigh); };
  if (threads > 1) {
    std::thread t(lowSide);
    highSide();
    t.join();
  } else {
    lowSide();
    highSide();
  }
  r.runs += runsLow + runsHigh;

  // All points in order of value; failed points cut the connected set
  r.points = low;
  r.points.push_back(fit);
  r.points.insert(r.points.end(), high.begin(), high.end());
  std::sort(r.points.begin(), r.points.end(),
            [](const ProfilePoint& a, const ProfilePoint& b) { return a.value < b.value; });
  size_t m = 0;
  for (size_t k = 0; k < r.points.size(); ++k)
    if (r.points[k].ok && (!r.points[m].ok || r.points[k].chi2 < r.points[m].chi2)) m = k;
  const double chiMin = r.points[m].chi2;
  r.best = r.points[m].value;
  auto rise = [&](size_t k) { return r.points[k].chi2 - chiMin; };
  // One end: from the minimum outwards to the first point above the level
  // (interpolated in the unit coordinate), else the last point reached
  auto end = [&](int dir, double& value, bool& open) {
    size_t k = m;
    for (;;) {
      const long next = static_cast<long>(k) + dir;
      if (next < 0 || next >= static_cast<long>(r.points.size()) || !r.points[next].ok) {
        value = r.points[k].value;
        open = true;  // the data do not close it here: a bound or a failed run
        return;
      }
      if (rise(next) > r.level) {
        const double ui = p.toUnit(r.points[k].value), uo = p.toUnit(r.points[next].value);
        const double ri = std::max(0.0, rise(k));
        const double w = (std::sqrt(r.level) - std::sqrt(ri)) / (std::sqrt(rise(next)) - std::sqrt(ri));
        value = p.fromUnit(ui + w * (uo - ui));
        open = false;
        return;
      }
      k = next;
    }
  };
  end(-1, r.lower, r.lowerOpen);
  end(+1, r.upper, r.upperOpen);
  r.profileLower = r.lower, r.profileUpper = r.upper;
  r.ok = true;
  return r;
}

double chiSquareQuantile(double confidence) {
  if (!(confidence > 0 && confidence < 1))
    throw std::invalid_argument("a confidence level must lie strictly between 0 and 1");
  double lo = 0, hi = 100;  // erf(sqrt(50)) = 1 to double precision
  for (int k = 0; k < 200; ++k) {
    const double q = 0.5 * (lo + hi);
    (std::erf(std::sqrt(0.5 * q)) < confidence ? lo : hi) = q;
  }
  return 0.5 * (lo + hi);
}

void widen(ProfileInterval& p, const FreeParameter& par, double delta) {
  if (!p.ok || !(delta > 0)) return;
  p.modelError = delta;
  p.lower = p.profileLower - delta, p.upper = p.profileUpper + delta;
  if (p.lower <= par.lower) p.lower = par.lower, p.lowerOpen = true;
  if (p.upper >= par.upper) p.upper = par.upper, p.upperOpen = true;
}

std::string describe(const ProfileInterval& p) {
  if (!p.ok) return "no interval (" + p.message + ")";
  std::ostringstream o;
  o << std::setprecision(3) << "[" << (p.lowerOpen ? "open at " : "") << p.lower << ", "
    << (p.upperOpen ? "open at " : "") << p.upper << "]";
  if (!p.unit.empty() && p.unit != "-") o << " " << p.unit;
  o << " at " << std::setprecision(2) << 100 * p.confidence << " %";
  return o.str();
}

}  // namespace modelGap
