// Where the model and the measurement disagree (issue 7, step 2): the
// residual per observable, per phase of the experiment and per outline
// point, against the noise level.
//
// Observations: the measured columns that the model also produces, on the
// data's own time base, each with its noise standard deviation sigma_c
// (given, or estimated by estimateNoise()). A model series is compared at
// the data times shifted by the clock offset, t_model = t_data - offset,
// by linear interpolation (resample()).
//
// Phases are time windows in the DATA's clock: given directly
// (phasesFromWindows), from a position column and thresholds
// (phasesFromPosition: phase k while threshold[k-1] <= x < threshold[k],
// for the passage through a constriction: approach, entry, inside, exit),
// or from the compression schedule in the model's clock shifted by the
// fitted offset.
//
// Significance: in a window with n samples of column c the statistic
// chi2 = sum (r_i / sigma_c)^2 is chi-square with n degrees of freedom if
// the residual is noise; z = (chi2 - n) / sqrt(2 n) is its standardised
// excess and the window is "significant" when z > 3 (about p < 0.002 for
// large n). The "gap" is the part of the RMSE that noise cannot explain,
// sqrt(max(RMSE^2 - sigma^2, 0)): the quantity a missing effect must
// remove (the RMSE of a perfect model is sigma, not 0).
#ifndef MODELGAP_GAPANALYSIS_H
#define MODELGAP_GAPANALYSIS_H

#include <string>
#include <vector>

#include "compressionModel.h"
#include "dataTable.h"

namespace modelGap {

struct Observations {
  std::string file;
  std::vector<double> time;                 // [s], data clock
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;  // values[c][i], SI
  std::vector<double> sigma;                // per column
  std::vector<bool> sigmaEstimated;
  int numSamples() const;                   // sum over columns
};

// The columns of `names` (all the model's columns found in the data if
// empty) with their noise; std::invalid_argument naming the file and the
// column if a requested one is missing.
Observations selectObservations(const DataTable& t, const std::vector<std::string>& names,
                                const std::vector<std::string>& modelColumns);

struct Phase {
  std::string name;
  double start = 0, end = 0;  // data clock [s], start <= t < end
};
std::vector<Phase> phasesFromWindows(const std::vector<Phase>& windows);
std::vector<Phase> phasesFromPosition(const std::vector<double>& time, const std::vector<double>& x,
                                      const std::vector<double>& thresholds,
                                      const std::vector<std::string>& names);
// approach, loading, hold, release, recovery of a schedule, shifted to the
// data clock by the offset.
std::vector<Phase> phasesFromSchedule(const LoadSchedule& s, double offset);

// Model resampled at the data times (offset applied), column by column in
// the order of obs.names; std::invalid_argument if a column is missing.
std::vector<std::vector<double>> modelAtData(const Observations& obs, const Series& model, double offset);

// chi2 of the whole data set for a model at an offset.
double chiSquare(const Observations& obs, const Series& model, double offset);

// The residual's correlation time tau = (long-run variance) / variance of
// z_ci = (y_ci - m_ci) / sigma_c along the rows, pooled over the columns:
// tau = 1 + 2 sum_{k=1..b} (1 - k/(b+1)) gamma_k / gamma_0 (Bartlett
// weights: the Newey & West 1987 estimator, never negative), gamma_k the
// lag-k autocovariance about ZERO (a constant bias is a correlated residual
// too), the bandwidth b from Andrews' (1991) AR(1) plug-in, b = 1.1447
// (alpha N)^(1/3), alpha = 4 rho^2 / ((1 - rho)^2 (1 + rho)^2), rho the lag-1
// autocorrelation, b <= N - 1. White noise gives tau ~ 1; a residual that a
// model error keeps smooth over L rows gives ~ L. At least 1 (a negative
// correlation is not taken as extra evidence); 1 with fewer than 8 rows.
double residualCorrelationTime(const Observations& obs, const Series& model, double offset);

struct WindowStats {
  std::string phase, column;
  int n = 0;
  double rmse = 0, maxError = 0, gap = 0, chi2 = 0, z = 0;
  bool significant = false;
};
// Per phase x column, plus a phase "all" for the whole record.
std::vector<WindowStats> analyseGap(const Observations& obs, const Series& model, double offset,
                                    const std::vector<Phase>& phases);

}  // namespace modelGap

#endif
