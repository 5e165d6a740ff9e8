// Fitting a model's free parameters to the observations with NLopt, and
// their uncertainties from the curvature of the misfit.
//
// Objective: chi2(theta) = min over the clock offset of
// sum_c sum_i ((y_ci - m_c(t_i - offset; theta)) / sigma_c)^2 (gapAnalysis.h),
// the offset profiled out by fitOffset() (series.h) for every theta: one
// model run per objective evaluation, the offset costs only interpolation.
//
// Optimiser: NLopt's LN_BOBYQA (Powell's bounded quadratic-model
// derivative-free method): the model is a simulation without gradients;
// BOBYQA needs few evaluations in 1-3 dimensions (2k+1 to start, then
// one per iteration) and respects bounds. The parameters are fitted in
// unit coordinates u in [0, 1] (FreeParameter::toUnit: linear, or
// logarithmic for factors spanning decades) so that one step size suits
// all; initial step 0.15, stop at |du| < tolerance (2e-3) or after
// maxEvaluations.
//
// A model run that fails (instability, bad input) at some theta makes the
// objective there 10 x the starting chi2 (BOBYQA then steers away); if the
// run at the starting point fails, the fit fails and says why.
//
// Uncertainties: H = the Hessian of chi2 in u by central differences (step
// h = 0.03, moved inside the bounds), covariance C_u = 2 H^-1 (chi2 = -2 ln
// likelihood + const for Gaussian noise), scaled by tau chi2_min / dof when
// that exceeds 1 (the residual is not only noise: the usual inflation, with
// the residual's correlation time tau, FitOptions, as in overdispersion()), and
// mapped to the parameters by their du/dtheta. A non-positive-definite H
// (a parameter at its bound, or flat) gives an infinite uncertainty.
// Where two parameters trade off (bending against the shear modulus), the
// correlation C_ab / sqrt(C_aa C_bb) and H's weakest eigenvector say which
// combination the data do not fix. The curvature is local: the intervals
// of named effects come from the profile likelihood (profile.h).
#ifndef MODELGAP_FIT_H
#define MODELGAP_FIT_H

#include <functional>
#include <string>
#include <vector>

#include "effects.h"
#include "gapAnalysis.h"

namespace modelGap {

using ModelFunction = std::function<Series(const ModelVariant&)>;

struct FitOptions {
  double maxOffset = 0.01;   // clock offset bracket [s]
  int maxEvaluations = 40;
  bool uncertainties = true;
  double hessianStep = 0.03;
  double initialStep = 0.15;       // BOBYQA's first step (unit coordinates)
  double fineInitialStep = 0.05;   // the same for the fine-shell stage (workflow.h)
  double correlationTime = 1;      // of the residual: the covariance scale is max(1, tau chi2/dof)
  double tolerance = 2e-3;         // stop at |du| below it (unit coordinates)
};

struct FitResult {
  bool ok = false;
  std::string message;               // why it failed
  std::vector<double> values;        // fitted parameters
  std::vector<double> sigmas;        // their standard uncertainties
  double offset = 0;
  double chi2 = 0;
  double startChi2 = 0;              // at the starting point
  int evaluations = 0, failedEvaluations = 0;
  Series series;                     // the model at the fit
  // From the curvature (fitUncertainties): the parameters' correlation
  // matrix (row-major, k x k; empty if H is not positive definite), and
  // the least identified direction, the eigenvector of H's smallest
  // eigenvalue in unit coordinates, with the standard deviation along it
  // (infinite if that eigenvalue is not positive: a flat direction)
  std::vector<double> correlations;
  std::vector<double> weakDirection;
  double weakSigma = 0;
};

// The model with these parameter values (offset profiled): chi2, series.
struct Evaluation {
  bool ok = false;
  std::string message;
  double chi2 = 0, offset = 0;
  Series series;
};
Evaluation evaluate(const Observations& obs, const ModelFunction& model,
                    const std::vector<FreeParameter>& params, const std::vector<double>& values,
                    const ModelVariant& base, double maxOffset);

FitResult fitParameters(const Observations& obs, const ModelFunction& model,
                        const std::vector<FreeParameter>& params, const std::vector<double>& start,
                        const ModelVariant& base, const FitOptions& opt);

// The uncertainties of a fit (above) at its values, for a fit made with
// uncertainties = false; sets r.sigmas and counts the runs.
void fitUncertainties(const Observations& obs, const ModelFunction& model,
                      const std::vector<FreeParameter>& params, const ModelVariant& base,
                      const FitOptions& opt, FitResult& r);

// Information criteria of a fit with k free parameters (the offset counts)
// to n samples, for Gaussian noise of known sigma: BIC = chi2 + k ln n
// (Schwarz 1978), AIC = chi2 + 2k (Akaike 1974), each up to a constant
// common to all models of the same data.
double bic(double chi2, int k, int n);
double aic(double chi2, int k);

// The same with overdispersion (quasi-likelihood, QAIC/QBIC: Burnham &
// Anderson 2002, sec. 6.5): when even the best model leaves a residual
// beyond the noise (chi2/dof = c > 1: a systematic model error, e.g. the
// shell's own discretisation against finer data), chi2 differences are
// worth 1/c of their face value. c = max(1, tau min over the models of
// chi2/(n - k)); bic(chi2/c, k, n), aic(chi2/c, k). tau is the best model's
// residual correlation time (gapAnalysis.h): chi2/dof is the residual's
// variance against the noise, c its LONG-RUN variance (the variance of its
// sums: a model error smooth over L rows moves a sum over them as much as
// L / tau independent samples, and so does every effect's fit to it). Without
// tau, a systematic residual (data from a finer shell than the model's)
// still credited a fitted parameter with n times the small share of it that
// the parameter's signature happens to match (tutorials/modelGap/README.md).
double overdispersion(const std::vector<double>& chi2, const std::vector<int>& k, int n,
                      double correlationTime = 1);
// The model of best chi2/(n - k) (the one that sets c), -1 if none.
int bestFittingModel(const std::vector<double>& chi2, const std::vector<int>& k, int n);

}  // namespace modelGap

#endif
