// The verdict of one round (decision.h).
#include "decision.h"

#include <sstream>

#include "workflow.h"

namespace modelGap {

RoundDecision decideRound(const std::vector<CandidateResult>& ranking, double threshold,
                          bool gapSignificant, const GapLeft& gap) {
  RoundDecision d;
  std::ostringstream v;
  const bool best = !ranking.empty() && ranking[0].status == "ok";
  d.unexplained = gapSignificant && !gap.closed();
  std::ostringstream left;  // what the best leaves, when it is unexplained
  left << gap.left << " of the gap " << gap.calibrated << " beyond the noise, more than half of it and more "
       << "than the model's resolution error " << gap.floor;
  if (!(best && ranking[0].deltaBic > threshold && gapSignificant)) {
    if (d.unexplained) {
      v << "unexplained: a significant gap that no candidate closes";
      if (best) v << "; the best, " << ranking[0].effect.name << " (dBIC " << ranking[0].deltaBic << "), leaves";
      else v << ": the recalibrated model leaves";
      v << " " << left.str() << "; none named";
      d.verdict = v.str();
      return d;
    }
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
    if (d.unexplained) v << "; the gap the best leaves is unexplained: " << left.str();
    d.verdict = v.str();
    return d;
  }

  d.named = 0;
  v << "missing effect: " << c.effect.name << " (dBIC " << c.deltaBic << " > " << threshold << ")";
  if (ranking.size() > 1 && ranking[1].status == "ok")
    v << "; runner-up " << ranking[1].effect.name << " behind by " << c.deltaBic - ranking[1].deltaBic;
  if (d.unexplained) v << "; the gap it leaves is unexplained: " << left.str();
  d.verdict = v.str();
  return d;
}

}  // namespace modelGap
