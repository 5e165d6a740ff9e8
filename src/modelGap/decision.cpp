// The verdict of one round (decision.h).
#include "decision.h"

#include <sstream>

#include "workflow.h"

namespace modelGap {

RoundDecision decideRound(const std::vector<CandidateResult>& ranking, double threshold,
                          bool gapSignificant) {
  RoundDecision d;
  std::ostringstream v;
  const bool best = !ranking.empty() && ranking[0].status == "ok";
  if (!(best && ranking[0].deltaBic > threshold && gapSignificant)) {
    v << "no significant missing effect";
    if (!gapSignificant) v << " (the recalibrated model agrees with the data within the noise)";
    else if (best)
      v << " (best " << ranking[0].effect.name << ", dBIC " << ranking[0].deltaBic
        << " <= " << threshold << ")";
    d.verdict = v.str();
    return d;
  }

  const CandidateResult& c = ranking[0];
  std::vector<int> tied;
  for (size_t j = 1; j < ranking.size(); ++j)
    if (ranking[j].status == "ok" && !(c.deltaBic - ranking[j].deltaBic > threshold))
      tied.push_back(static_cast<int>(j));

  if (!tied.empty()) {
    d.ambiguous.push_back(0);
    d.ambiguous.insert(d.ambiguous.end(), tied.begin(), tied.end());
    v << "ambiguous between ";
    for (size_t k = 0; k < d.ambiguous.size(); ++k) {
      const CandidateResult& a = ranking[d.ambiguous[k]];
      v << (k == 0 ? "" : k + 1 == d.ambiguous.size() ? " and " : ", ") << a.effect.name << " (dBIC "
        << a.deltaBic << ")";
    }
    v << ": within " << threshold << " of each other, none named; a measurement that separates "
      << "them is needed";
    d.verdict = v.str();
    return d;
  }

  d.named = 0;
  v << "missing effect: " << c.effect.name << " (dBIC " << c.deltaBic << " > " << threshold << ")";
  if (ranking.size() > 1 && ranking[1].status == "ok")
    v << "; runner-up " << ranking[1].effect.name << " behind by " << c.deltaBic - ranking[1].deltaBic;
  d.verdict = v.str();
  return d;
}

}  // namespace modelGap
