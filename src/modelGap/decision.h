// The verdict of one round of the discrepancy workflow (workflow.h): from
// the candidates ranked by dBIC = BIC(recalibrated) - BIC(candidate), best
// first, name the best one, call the round ambiguous, or name none.
//
//   - named: the best candidate scores dBIC > threshold, the recalibrated
//     model's gap is significant, and every other candidate is more than
//     threshold behind it (BIC_j - BIC_best > threshold: the data prefer
//     the best over each one as strongly as they prefer it over no effect);
//   - ambiguous: as named, but one or more other candidates are within
//     threshold of the best. The data cannot tell them apart, so none is
//     named; the report lists them (a measurement that separates them is
//     needed). Kass & Raftery (1995) give the scale of the threshold.
//   - none: no candidate clears the threshold, or the gap is not
//     significant.
// Besides, the round's gap is "unexplained" when it is significant but
// the best candidate does not close it (GapLeft: it leaves more than half
// of the recalibrated model's gap beyond the noise, and more than the
// model's own resolution error). With none named the verdict is then
// "unexplained" instead of "no significant missing effect"; a named effect
// is kept (it explains part: two effects at once are found one per round,
// workflow.h) and the verdict adds that the gap it leaves is unexplained.
#ifndef MODELGAP_DECISION_H
#define MODELGAP_DECISION_H

#include <string>
#include <vector>

namespace modelGap {

struct CandidateResult;

// What the best candidate leaves of the gap (workflow.h, overallGap: RMSE
// beyond the noise, over the observables): the recalibrated model's, the
// best fit's, and the floor below which a gap is the model's own
// resolution error (unexplainedGap.h). The defaults close every gap.
struct GapLeft {
  double calibrated = 0, left = 0, floor = 0;
  bool closed() const { return !(left > 0.5 * calibrated && left > floor); }
};

struct RoundDecision {
  int named = -1;                       // index in the ranking, -1 = none
  std::vector<int> ambiguous;           // indices tied with the best (best first)
  bool unexplained = false;             // a significant gap the best candidate does not close
  std::string verdict;                  // one line for the report
};

// ranking: best first, the candidates whose fit failed (status != "ok")
// last. threshold: the dBIC that names an effect (bicThreshold).
RoundDecision decideRound(const std::vector<CandidateResult>& ranking, double threshold,
                          bool gapSignificant, const GapLeft& gap = GapLeft());

}  // namespace modelGap

#endif
