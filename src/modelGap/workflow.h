// The discrepancy workflow (issue 7): align, locate the gap, recalibrate,
// try every candidate effect, name the best one if it clears the
// threshold, add it and show the gap before and after; optionally again
// for a second effect.
//
// Model selection. Every model is scored by BIC = chi2 + k ln n (fit.h) with
// k its free parameters INCLUDING the clock offset and the recalibrated
// existing parameters, n the number of samples (all columns). A candidate's
// score is dBIC = BIC(recalibrated model) - BIC(candidate): its gain in fit
// minus its cost in parameters. The best candidate is named when
// dBIC > bicThreshold (default 10: "very strong" evidence on Kass & Raftery's
// 1995 scale, a likelihood ratio of ~150), AND the recalibrated model's gap
// is significant somewhere (gapAnalysis.h: z > 3 in a phase), AND no other
// candidate is within bicThreshold of it (else "ambiguous between A and B",
// none named); otherwise "no significant missing effect" (decision.h). The
// runner-up and its distance are reported. AIC is reported alongside. A
// significant gap the best candidate does not close is "unexplained"
// besides (decision.h; unexplainedGap.h: where the gap is left and a hint
// of its shape): with none named it replaces "no significant missing
// effect"; a named effect is kept, so that the next round can explain
// the rest.
// Overdispersion: when even the best-fitting model (calibrated or any
// candidate) has chi2/dof = c > 1, every chi2 is divided by c before the
// scores (quasi-likelihood QBIC, fit.h): the residual is then not only the
// noise, and its systematic part must not be credited to an effect. c is
// the residual's LONG-RUN variance against the noise: chi2/dof times the
// best model's residual correlation time tau (gapAnalysis.h), since a
// systematic residual is smooth in time and n correlated samples weigh as
// n/tau independent ones. Measured on data from a 1282-vertex shell with
// NO hidden effect (the workflow's fine shell has 642; `modelGapSynthetic
// hidden none -dataVertices 1282`): seed 16, bending rigidity x 0.99 at
// face value dBIC 18.8, with chi2/dof alone (c = 3.0) 1.7, with tau (4.9-
// 5.5: c = 16) below 0; seed 32 bending x 0.98, 13.5 with chi2/dof (c =
// 2.5) and -2.8 with tau (c = 12.6): none named. Where the right effect
// fits the data to their noise, tau = 1.00-1.12 and the scores hardly
// change. The limit (tutorials/modelGap/README.md): an effect no larger
// than the fine shell's own discretisation error is not separated from it.
//
// Each candidate's fit starts from the best of four points: the effect
// off (the recalibrated model) and the effect at 0.4, 1 and 2.5 x its
// nominal strength (multi-start over the strength range; candidateFit.cpp).
//
// Strength of a named effect: each of its parameters gets a profile-
// likelihood interval (profile.h; the calibration refitted at every point)
// on the candidate's surrogate with the correction at its fit, at the
// round's overdispersion, widened on each side by the shell's share: the
// shift of the estimate between the same fit on the coarse shell alone
// and on the fine one, taken as the bound of the error the fine shell
// still makes (the shell's error shrinks with its resolution, from 162-642
// to 642-2562 vertices: tutorials/modelGap/doc/notes.md; the statistical
// interval alone, blind to that error, held the truth of data from a
// finer shell too rarely). The curvature's +- and the parameters'
// correlation are reported beside it (fit.h).
//
// Which measurement would separate the two best candidates (when the
// round is ambiguous, or always with designAlways): both at their fits,
// under alternative experiments on the scoring shell (experimentDesign.h).
//
// Supporting evidence: each effect's own signature s = m(nominal strength)
// - m(recalibrated) (the change the effect makes at its catalogue's
// nominal value, NOT at the fitted one, so it is independent of the fit),
// correlated with the recalibrated model's residual r = data - m, both
// scaled by 1/sigma and concatenated over the columns (Pearson r).
//
// Concurrency: the candidates are independent fits; they run on
// `threads` std::threads (each evaluation builds its own
// dpd::SpheroidModel; nothing is shared but the read-only inputs).
//
// Time step: one fixed DPD step for every evaluation of a fit, the
// smallest stable step over the base and the fit's parameters at their
// bounds, so that a parameter's effect is never mixed with a change of
// step (a stiff corner, e.g. bending x 30, slows only its own candidate).
//
// Bounds (widenBounds): an effect's upper bound is the catalogue's guess
// of its range. A fit that ends on it is continued once with the bound
// doubled, at the step stable over the new bounds (effects.h,
// widenUpperBoundsAt; candidateFit.cpp), so that an effect stronger than
// the catalogue expects is still found. (The profile of an interval open
// at such a bound is not redone beyond it: tutorials/modelGap/doc/notes.md,
// "Beyond the catalogue's bounds".)
//
// Discretisation (modelErrorVertices > 0): the workflow's shell is coarse,
// and a real spheroid (or finer synthetic data) differs from it by its
// discretisation error, systematic and 8 x the camera's noise for 162
// against 642 vertices (measured: RMS 0.02 on the mean strain). Taken at
// face value, chi2 would reward any parameter that bends the coarse model
// towards the fine one (measured: membrane viscosity "found" with dBIC 444
// in data without any hidden effect). So every fit runs on two shells:
//   1. the surrogate: the coarse shell plus the correction d = m_fine -
//      m_coarse (per observable, in time) computed at the fit's start point
//      (the model as given; for a candidate the recalibrated model), fitted
//      with maxEvaluations runs;
//   2. the fine shell itself (modelErrorVertices vertices, e.g. 642 for
//      162), fitted from the surrogate's optimum with fineEvaluations runs
//      (first step fineInitialStep): its chi2, offset and series are the
//      fit's result. The model as given, the recalibrated one and every
//      candidate are scored on the fine shell alike.
// Why stage 2 (measured with `modelGapSynthetic decompose <effect>`, 642-
// vertex data, seed 11): the correction is exact only where it was
// computed. The EFFECTS themselves act differently on the two shells, so
// the coarse shell + the correction at the TRUE parameters of the data
// still leaves 58-98 % of the effect's RMSE (prestress 58 %, core
// compressibility 66 %, adhesion 80 %, membrane viscosity 80 %, wall
// friction 98 %): no fit of the surrogate alone could halve the gap, and
// for membrane viscosity (a change of timing) the correction misplaced in
// time even made the true value worse than no correction, so another
// candidate won. The surrogate finds the region, the fine shell decides.
// Caveat: the fine shell is not resolution-converged: data from a finer
// shell (1282 vertices) differ from it by RMS 0.003 at the true
// parameters (2562: 0.0075; `decompose none -dataVertices N`), which is
// what the correlation time in the overdispersion (above) keeps from being
// named; an effect smaller than that error is not found from such data
// (tests/modelGap/CMakeLists.txt).
#ifndef MODELGAP_WORKFLOW_H
#define MODELGAP_WORKFLOW_H

#include <string>
#include <vector>

#include "compressionModel.h"
#include <functional>
#include <string>

#include "decision.h"
#include "effects.h"
#include "experimentDesign.h"
#include "fit.h"
#include "gapAnalysis.h"
#include "profile.h"
#include "unexplainedGap.h"

namespace modelGap {

struct WorkflowOptions {
  std::vector<FreeParameter> calibration;   // existing parameters to recalibrate
  std::vector<Effect> catalogue;
  double bicThreshold = 10;
  int threads = 2;
  int maxEffects = 1;                       // rounds (1: one effect, 2: a second one)
  FitOptions fit;
  int modelErrorVertices = 0;               // 0: no discretisation correction
  int fineEvaluations = 12;                 // runs of the fine shell per fit (with a correction)
  std::vector<Phase> phases;                // empty: from the load schedule
  bool intervals = true;                    // profile-likelihood intervals of a named effect
  bool widenBounds = true;                  // continue a fit that lies on an effect's upper
                                            // bound beyond it (effects.h, widenUpperBoundsAt)
  bool designAlways = false;                // the separating measurement also when not ambiguous
  ProfileOptions profile;
  bool verbose = true;
  // The program's hooks (shellHooks.h): run a fluidForces effect's command
  // in its flow case, true on success (unset: such a candidate reads the
  // case's results as they are); draw a gnuplot script in a directory,
  // true if drawn (unset: the report has no pictures)
  std::function<bool(const std::string& caseDir, const std::string& command)> runFlowCase;
  std::function<bool(const std::string& dir, const std::string& script)> plot;
};

struct CandidateResult {
  Effect effect;
  std::string status;   // "ok", "failed", "unavailable"
  std::string message;
  FitResult fit;        // calibration parameters first, then the effect's
  std::vector<FreeParameter> parameters;
  int k = 0;
  double bic = 0, aic = 0, deltaBic = 0, deltaAic = 0, signatureCorrelation = 0;
  Series correction;    // the discretisation correction at the fit (if on)
  std::vector<ProfileInterval> intervals;  // of the effect's parameters, if named (profile.h)
};

struct RoundResult {
  ModelVariant base;                   // the model this round starts from
  std::vector<std::string> baseEffects;
  FitResult original;                  // as given (no fit, offset only)
  FitResult calibrated;                // existing parameters refitted
  int kCalibrated = 0;
  double bicCalibrated = 0, aicCalibrated = 0;
  double overdispersion = 1;           // c of the scores (fit.h), >= 1
  double correlationTime = 1;          // tau of the best model's residual (gapAnalysis.h)
  std::vector<CandidateResult> ranking;  // best first; failed/unavailable last
  int named = -1;                      // index in ranking, -1 = none
  std::vector<std::string> ambiguous;  // tied with the best, none named (decision.h)
  bool unexplained = false;            // a significant gap the best candidate does not close (decision.h)
  GapLeft gapLeft;                     // what the best candidate leaves of the gap
  GapShape gapShape;                   // where and what shape, if unexplained (unexplainedGap.h)
  DesignResult design;                 // which measurement separates the two best (rows empty: not run)
  std::string verdict;
  bool gapSignificant = false;
  std::vector<Phase> phases;           // data clock (calibrated offset)
  std::vector<WindowStats> gapOriginal, gapCalibrated, gapAfter, gapBest;  // gapBest: the best candidate's
  double timeStep = 0;                 // [s]
  double wallSeconds = 0;
};

struct WorkflowResult {
  std::vector<RoundResult> rounds;
  Observations observations;           // with sigma_eff
  std::vector<double> sigmaNoise, sigmaModel;
  int numSamples = 0;
  std::vector<std::string> named;      // effects named, in order
};

// s + corr (resampled at s's times) column by column; s if corr is null.
Series applyCorrection(Series s, const Series* corr);

WorkflowResult runWorkflow(const Observations& obs, const CompressionSetup& setup,
                           const WorkflowOptions& opt);

// One-line-per-candidate summary for the terminal.
std::string summary(const WorkflowResult& r);

// RMSE / gap of the phase "all", averaged over columns.
double overallGap(const std::vector<WindowStats>& w);
double overallRmse(const std::vector<WindowStats>& w);

}  // namespace modelGap

#endif
