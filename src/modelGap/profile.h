// Profile-likelihood intervals of fitted parameters (issue 25, item 4).
//
// The profile of parameter j is PL(theta_j) = min over the other free
// parameters of chi2 (the clock offset profiled as in every fit, fit.h).
// With the overdispersion c of the round (quasi-likelihood, fit.h) the
// interval at confidence level 1 - alpha is
//   { theta_j : (PL(theta_j) - chi2_min) / c <= q },
// q the chi-square quantile of one degree of freedom (3.84 at 95 %):
// Venzon & Moolgavkar 1988; Pawitan, In All Likelihood (2001) sec. 2.6;
// Burnham & Anderson (2002) sec. 6.5 for the division by c. Unlike the
// curvature (fit.h) it follows a misfit that is not quadratic, and it says
// when the data do not close the interval before a bound ("open").
//
// Search, each side of the fit in the parameter's unit coordinate (fit.h):
// points at firstStep, 2, 4, 8 ... firstStep from it until the profile
// exceeds q or the bound is reached, then `bisections` narrowings of the
// last bracket; every point refits the other parameters (BOBYQA from the
// neighbouring point's values, at most `evaluations` runs). The narrowing
// and the ends interpolate in the root of the rise, which is linear in
// the parameter where the profile is quadratic. If a point fits better
// than the fit itself (it was not at the optimum), the minimum moves there
// and the interval is the connected set about it.
#ifndef MODELGAP_PROFILE_H
#define MODELGAP_PROFILE_H

#include <string>
#include <vector>

#include "fit.h"

namespace modelGap {

struct ProfileOptions {
  double quantile = 3.84;  // chi-square(1) quantile: 95 %
  double firstStep = 0.02; // unit coordinates
  int bisections = 3;
  int evaluations = 12;    // runs per refit of the other parameters
  double tolerance = 1e-4; // of the refit (unit coordinates, fit.h): finer than the fit's,
                           // since an unconverged refit raises the profile
  double maxOffset = 0.01; // clock offset bracket [s]
};

struct ProfilePoint {
  double value = 0;        // theta_j
  double chi2 = 0;         // PL(theta_j)
  bool ok = false;
};

struct ProfileInterval {
  bool ok = false;
  std::string message;     // why not
  std::string parameter, unit;
  double best = 0;         // the profile's minimum
  double lower = 0, upper = 0;
  bool lowerOpen = false, upperOpen = false;  // reaches the bound: not closed by the data
  double level = 0;        // the chi2 rise that bounds it: q c
  double confidence = 0;   // P(chi-square(1) <= q) = erf(sqrt(q / 2))
  int runs = 0;
  std::vector<ProfilePoint> points;  // in increasing value
  double profileLower = 0, profileUpper = 0;  // the profile's own ends
  double modelError = 0;   // the allowance added on each side (widen)
  bool contains(double x) const { return ok && x >= lower && x <= upper; }
};

// The interval of params[j] about the fit `values` (all params), at
// overdispersion c >= 1; the two sides run on two threads if threads > 1.
ProfileInterval profileInterval(const Observations& obs, const ModelFunction& model,
                                const std::vector<FreeParameter>& params,
                                const std::vector<double>& values, size_t j,
                                const ModelVariant& base, double overdispersion,
                                const ProfileOptions& opt, int threads = 2);

// The quantile q of chi-square(1) at confidence p in (0, 1): the root of
// erf(sqrt(q / 2)) = p (3.84 at 0.95); std::invalid_argument outside
double chiSquareQuantile(double confidence);

// Widen the interval by a model-error allowance delta >= 0 on each side
// (a bound on the estimate's shift, added linearly to the statistical
// ends), clamped to the parameter's bounds (an end clamped is open)
void widen(ProfileInterval& p, const FreeParameter& par, double delta);

// The interval as text: "[lo, hi] unit at 95 %", an open end (a bound
// the data do not move away from) marked "open at"
std::string describe(const ProfileInterval& p);

}  // namespace modelGap

#endif
