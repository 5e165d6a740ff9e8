// A significant gap that no candidate closes (issue 25, item 5): the
// model's resolution floor that decides it (decision.h, GapLeft), where the
// gap is left, and a hint of what shape it has.
//
// Floor: the RMS over the data's frames of the discretisation correction
// d = m_fine - m_coarse at the recalibrated parameters (workflow.h), over
// the observables as overallGap. A gap no larger is what the fine shell
// may itself still miss (its error shrinks with refinement and stays
// below the coarse-to-fine difference: tutorials/modelGap/doc/notes.md),
// so it cannot be called unexplained. 0 without a correction.
//
// Shape, as a hint (not a verdict): the recalibrated model's residual of
// the segment strains, r_k(t) / sigma_k, regressed on a library of terms
// g(t) h(theta_k) - g: the load s(t), its rate ds/dt, its history
// (integral of s), after the release (1 once t > releaseEnd); h: 1 and
// cos n theta_k, sin n theta_k up to n = N/2 (a complete basis of the N
// segments), theta_k segment k's mid-angle from +u (outlineStrain.h) - by
// sequentially thresholded least squares (SINDy: Brunton, Proctor & Kutz
// 2016, PNAS 113:3932): fit all terms, drop those that explain less than
// minShare of the residual's sum of squares, refit until none is dropped.
// Every catalogue effect is symmetric about both of the load's axes, so it
// makes only h = 1 and cos n theta of even n; any other kept term (cos of
// odd n: antisymmetric along u; sin: along v) points at an asymmetry of
// the load or the material, which the hint says.
#ifndef MODELGAP_UNEXPLAINEDGAP_H
#define MODELGAP_UNEXPLAINEDGAP_H

#include <string>
#include <utility>
#include <vector>

#include "compressionModel.h"
#include "gapAnalysis.h"

namespace modelGap {

double resolutionFloor(const Observations& obs, const Series& correction, double offset);

struct ResidualTerm {
  std::string time, pattern;  // e.g. "load rate", "cos 1 theta"
  bool asymmetric = false;    // a pattern no catalogue effect makes (below)
  double coefficient = 0;     // in units of sigma
  double share = 0;           // beta^2 |x|^2 / |r|^2: its part of the residual's sum of squares
};

struct GapShape {
  std::vector<std::pair<std::string, double>> phases;  // (phase, gap), largest first
  std::vector<std::pair<std::string, double>> points;  // (segment column, gap), largest first
  std::vector<ResidualTerm> terms;                     // kept by the regression, largest share first
  double explained = 0;                                // R^2 of the kept terms together
  double asymmetricShare = 0;                          // the shares of the asymmetric terms
  std::string hint;                                    // one line
};

// gap: the best candidate's windows (per phase and column; analyseGap);
// residualModel, offset: the recalibrated model and its clock offset.
GapShape describeGap(const Observations& obs, const std::vector<WindowStats>& gap,
                     const Series& residualModel, double offset, const LoadSchedule& schedule,
                     double minShare = 0.05);

}  // namespace modelGap

#endif
