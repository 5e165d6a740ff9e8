// The verdict of a round (decision.h) on made-up rankings: the best
// candidate is named only when it clears the threshold, the gap is
// significant and no other fitted candidate is within the threshold of it;
// otherwise the round is ambiguous between the tied ones, or names none.
#include <gtest/gtest.h>

#include "decision.h"
#include "workflow.h"

using namespace modelGap;

namespace {

std::vector<CandidateResult> ranking(const std::vector<std::pair<std::string, double>>& scores,
                                     const std::string& failed = "") {
  std::vector<CandidateResult> r;
  for (const auto& s : scores) {
    CandidateResult c;
    c.effect.name = s.first;
    c.deltaBic = s.second;
    c.status = s.first == failed ? "failed" : "ok";
    r.push_back(c);
  }
  return r;
}

}  // namespace

TEST(modelGapDecision, NamesTheBestWhenEveryOtherIsFarBehind) {
  const RoundDecision d = decideRound(ranking({{"prestress", 50}, {"adhesion", 30}}), 10, true);
  EXPECT_EQ(d.named, 0);
  EXPECT_TRUE(d.ambiguous.empty());
  EXPECT_NE(d.verdict.find("missing effect: prestress"), std::string::npos) << d.verdict;
  EXPECT_NE(d.verdict.find("runner-up adhesion behind by 20"), std::string::npos) << d.verdict;
}

TEST(modelGapDecision, TwoCandidatesWithinTheThresholdAreAmbiguous) {
  const RoundDecision d =
      decideRound(ranking({{"membraneViscosity", 86}, {"prestress", 80}, {"adhesion", 20}}), 10, true);
  EXPECT_EQ(d.named, -1);
  EXPECT_EQ(d.ambiguous, (std::vector<int>{0, 1}));
  EXPECT_NE(d.verdict.find("ambiguous between membraneViscosity (dBIC 86) and prestress (dBIC 80)"),
            std::string::npos)
      << d.verdict;
  EXPECT_EQ(d.verdict.find("missing effect"), std::string::npos) << d.verdict;
}

TEST(modelGapDecision, EveryTiedCandidateIsListedAndTheThresholdItselfTies) {
  const RoundDecision d =
      decideRound(ranking({{"a", 50}, {"b", 44}, {"c", 40}, {"d", 39.9}}), 10, true);
  EXPECT_EQ(d.named, -1);
  EXPECT_EQ(d.ambiguous, (std::vector<int>{0, 1, 2}));
  EXPECT_NE(d.verdict.find("ambiguous between a (dBIC 50), b (dBIC 44) and c (dBIC 40)"),
            std::string::npos)
      << d.verdict;
}

TEST(modelGapDecision, AFailedFitDoesNotTie) {
  const RoundDecision d = decideRound(ranking({{"a", 50}, {"b", 49}}, "b"), 10, true);
  EXPECT_EQ(d.named, 0);
  EXPECT_TRUE(d.ambiguous.empty());
}

TEST(modelGapDecision, NothingNamedBelowTheThresholdOrWithoutASignificantGap) {
  const RoundDecision low = decideRound(ranking({{"a", 8}, {"b", 1}}), 10, true);
  EXPECT_EQ(low.named, -1);
  EXPECT_TRUE(low.ambiguous.empty());
  EXPECT_NE(low.verdict.find("no significant missing effect (best a, dBIC 8 <= 10)"), std::string::npos)
      << low.verdict;
  const RoundDecision flat = decideRound(ranking({{"a", 100}, {"b", 95}}), 10, false);
  EXPECT_EQ(flat.named, -1);
  EXPECT_TRUE(flat.ambiguous.empty());
  EXPECT_NE(flat.verdict.find("within the noise"), std::string::npos) << flat.verdict;
}

TEST(modelGapDecision, AGapTheBestLeavesAboveHalfAndAboveTheFloorIsUnexplained) {
  GapLeft g;
  g.calibrated = 0.02, g.left = 0.018, g.floor = 0.012;
  const RoundDecision none = decideRound(ranking({{"a", 3}, {"b", 1}}), 10, true, g);
  EXPECT_TRUE(none.unexplained);
  EXPECT_EQ(none.named, -1);
  EXPECT_NE(none.verdict.find("unexplained: a significant gap"), std::string::npos) << none.verdict;
  EXPECT_NE(none.verdict.find("the best, a (dBIC 3), leaves 0.018"), std::string::npos) << none.verdict;
  EXPECT_EQ(none.verdict.find("no significant missing effect"), std::string::npos) << none.verdict;
  // a clear winner that closes only part: named (the next round may find
  // the rest), and the rest called unexplained
  const RoundDecision part = decideRound(ranking({{"a", 300}, {"b", 20}}), 10, true, g);
  EXPECT_TRUE(part.unexplained);
  EXPECT_EQ(part.named, 0);
  EXPECT_NE(part.verdict.find("missing effect: a"), std::string::npos) << part.verdict;
  EXPECT_NE(part.verdict.find("the gap it leaves is unexplained: 0.018"), std::string::npos) << part.verdict;
}

TEST(modelGapDecision, AGapClosedByHalfOrDownToTheFloorIsNotUnexplained) {
  GapLeft half;
  half.calibrated = 0.02, half.left = 0.0099, half.floor = 0.001;  // more than half closed
  const RoundDecision h = decideRound(ranking({{"a", 300}, {"b", 20}}), 10, true, half);
  EXPECT_FALSE(h.unexplained);
  EXPECT_EQ(h.named, 0);
  GapLeft floor;
  floor.calibrated = 0.006, floor.left = 0.005, floor.floor = 0.0051;  // what is left is the model's resolution
  const RoundDecision f = decideRound(ranking({{"a", 30}, {"b", 2}}), 10, true, floor);
  EXPECT_FALSE(f.unexplained);
  EXPECT_EQ(f.named, 0);
  // no significant gap: never unexplained
  GapLeft big;
  big.calibrated = 0.02, big.left = 0.02;
  EXPECT_FALSE(decideRound(ranking({{"a", 1}}), 10, false, big).unexplained);
}
