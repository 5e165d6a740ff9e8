// The fits of the discrepancy workflow's candidates (workflow.h): the DPD
// step of a round, the discretisation correction between the two shells,
// the fit on both shells, one candidate's fit with its scores, a named
// one's strength intervals and the measurement that separates two.
// Internal to src/modelGap (namespace detail).
#ifndef MODELGAP_CANDIDATEFIT_H
#define MODELGAP_CANDIDATEFIT_H

#include <vector>

#include "workflow.h"

namespace modelGap {
namespace detail {

// The smallest stable DPD step over the base and the parameters' bounds
double roundTimeStep(const CompressionSetup& setup, const ModelVariant& base,
                     const std::vector<FreeParameter>& cal, const std::vector<Effect>& cat);

// The discretisation correction at a variant: d = m_fine - m_coarse on the
// coarse run's time base.
Series correctionAt(const CompressionSetup& coarse, const CompressionSetup& fine,
                    const ModelVariant& v);

// The two shells of a fit: the coarse one (the surrogate the optimiser
// calls) and, with a correction, the fine one; each with the smallest
// stable step over the fit's parameters at their bounds.
struct Shells {
  CompressionSetup coarse, fine;
  bool corrected = false;
};

// The fit on the two shells; corr is the correction at the start on entry,
// at the result on return (candidateFit.cpp)
FitResult correctedFit(const Observations& obs, const Shells& sh,
                       const std::vector<FreeParameter>& params, const std::vector<double>& start,
                       const ModelVariant& base, const FitOptions& fo, int fineEvaluations,
                       Series& corr);

// Residual-signature correlation (workflow.h)
double signatureCorrelation(const Observations& obs, const Series& base, const Series& nominal,
                            double offset);

// A candidate whose fit lies on an effect's upper bound, continued once
// beyond it (workflow.h, "Bounds"); the widened bounds, "" if none
std::string continueBeyondBounds(const Observations& obs, const Shells& shells,
                                 const ModelVariant& base, const std::vector<FreeParameter>& cal,
                                 const FitOptions& fo, int fineEvaluations, CandidateResult& c);

// One candidate's fit and its scores against the recalibrated model
CandidateResult runCandidate(const Observations& obs, const Shells& shells,
                             const ModelVariant& base, const std::vector<FreeParameter>& cal,
                             const std::vector<double>& calValues, const Effect& e,
                             const FitResult& calibrated, const FitOptions& fo,
                             const Series& calibratedCorrection, int fineEvaluations,
                             const WorkflowOptions& opt);

// The model a candidate's uncertainties and profile are computed on: the
// coarse shell plus its correction at the fit (when corrected), at the
// candidate's own step or the smaller one stable with all its parameters
// at their stiffest bounds at once; it owns copies of both
ModelFunction candidateSurrogate(const CompressionSetup& roundSetup, const ModelVariant& base,
                                 const std::vector<FreeParameter>& cal, const CandidateResult& c,
                                 bool corrected);

// The named candidate's profile-likelihood intervals (profile.h) on its
// surrogate, widened by the shell's share: the estimate's shift from the
// same fit on the coarse shell alone (workflow.h); nothing for fluidForces
void strengthIntervals(const Observations& obs, const Shells& shells, const ModelVariant& base,
                       const std::vector<FreeParameter>& cal, double overdispersion,
                       const WorkflowOptions& opt, CandidateResult& c);

// The experiment that would separate candidates a and b, each at its fit,
// on the scoring shell (experimentDesign.h); no rows unless both ran and
// neither is fluidForces
DesignResult separatingMeasurement(const Observations& obs, const Shells& shells,
                                   const ModelVariant& base, const CandidateResult& a,
                                   const CandidateResult& b, double overdispersion,
                                   const WorkflowOptions& opt);

}  // namespace detail
}  // namespace modelGap

#endif
