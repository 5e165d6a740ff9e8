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
#ifndef MODELGAP_DECISION_H
#define MODELGAP_DECISION_H

#include <string>
#include <vector>

namespace modelGap {

struct CandidateResult;

struct RoundDecision {
  int named = -1;                       // index in the ranking, -1 = none
  std::vector<int> ambiguous;           // indices tied with the best (best first)
  std::string verdict;                  // one line for the report
};

// ranking: best first, the candidates whose fit failed (status != "ok")
// last. threshold: the dBIC that names an effect (bicThreshold).
RoundDecision decideRound(const std::vector<CandidateResult>& ranking, double threshold,
                          bool gapSignificant);

}  // namespace modelGap

#endif
