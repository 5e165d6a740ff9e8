// A significant gap no candidate closes (unexplainedGap.h).
#include "unexplainedGap.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "series.h"

namespace modelGap {

double resolutionFloor(const Observations& obs, const Series& correction, double offset) {
  std::vector<double> tm(obs.time.size());
  for (size_t i = 0; i < tm.size(); ++i) tm[i] = obs.time[i] - offset;
  double s = 0;
  int n = 0;
  for (size_t c = 0; c < obs.names.size(); ++c) {
    const int k = correction.find(obs.names[c]);
    double ss = 0;
    if (k >= 0) {
      const std::vector<double> d = resample(correction.time, correction.values[k], tm);
      for (double x : d) ss += x * x;
      ss /= std::max<size_t>(1, d.size());
    }
    s += ss, ++n;
  }
  return n ? std::sqrt(s / n) : 0.0;
}

namespace {

const char* const kTimeTerms[] = {"load", "load rate", "load history", "after release"};
constexpr int kNumTimeTerms = 4;

// The angular patterns h of N segments: 1, cos n theta and sin n theta for
// n = 1 .. N/2 (sin (N/2) theta vanishes at the segments): N in all
struct Pattern {
  bool sine;
  int n;
  std::string name() const { return n == 0 ? "uniform" : (sine ? "sin " : "cos ") + std::to_string(n) + " theta"; }
  double at(double theta) const { return n == 0 ? 1.0 : sine ? std::sin(n * theta) : std::cos(n * theta); }
  // Catalogue effects are symmetric about u and about v: only cos of even n
  bool symmetric() const { return !sine && n % 2 == 0; }
};
std::vector<Pattern> patterns(int numSegments) {
  std::vector<Pattern> p{{false, 0}};
  for (int n = 1; 2 * n <= numSegments; ++n) {
    p.push_back({false, n});
    if (2 * n < numSegments) p.push_back({true, n});
  }
  return p;
}

// g(tau) of the time terms at model times, each scaled to a peak |g| of 1
std::vector<std::vector<double>> timeTerms(const std::vector<double>& tau, const LoadSchedule& s) {
  std::vector<std::vector<double>> g(kNumTimeTerms, std::vector<double>(tau.size(), 0.0));
  double history = 0;
  for (size_t i = 0; i < tau.size(); ++i) {
    const double t = tau[i];
    g[0][i] = s.factor(t);
    if (t > s.loadStart && t < s.loadEnd) g[1][i] = 1 / (s.loadEnd - s.loadStart);
    if (t > s.releaseStart && t < s.releaseEnd) g[1][i] = -1 / (s.releaseEnd - s.releaseStart);
    if (i > 0) history += 0.5 * (g[0][i] + g[0][i - 1]) * (tau[i] - tau[i - 1]);
    g[2][i] = history;
    g[3][i] = t > s.releaseEnd ? 1.0 : 0.0;
  }
  for (std::vector<double>& x : g) {
    double m = 0;
    for (double v : x) m = std::max(m, std::abs(v));
    if (m > 0)
      for (double& v : x) v /= m;
  }
  return g;
}

std::string describeTerm(const ResidualTerm& t, const Pattern& p) {
  std::string h = p.n == 0          ? "uniform over the outline (a size or stiffness)"
                  : p.symmetric()   ? t.pattern + ", symmetric about both image axes as the catalogue's effects"
                  : !p.sine         ? t.pattern + ", antisymmetric along the image horizontal u"
                  : p.n % 2 == 0    ? t.pattern + ", antisymmetric along u and along v"
                                    : t.pattern + ", antisymmetric along the image vertical v";
  std::string g = t.time == "load"           ? "following the load"
                  : t.time == "load rate"    ? "following the load's rate (viscous)"
                  : t.time == "load history" ? "growing with the load's history (creep)"
                                             : "a set left after the release";
  return h + ", " + g;
}

}  // namespace

GapShape describeGap(const Observations& obs, const std::vector<WindowStats>& gap,
                     const Series& residualModel, double offset, const LoadSchedule& schedule,
                     double minShare) {
  GapShape out;
  // Where: phases (over the columns) and outline points, largest gap first
  std::vector<std::string> phaseNames;
  std::vector<double> phaseSum, phaseN;
  for (const WindowStats& w : gap) {
    if (w.phase == "all") {
      if (w.column.rfind("segmentStrain", 0) == 0) out.points.push_back({w.column, w.gap});
      continue;
    }
    auto it = std::find(phaseNames.begin(), phaseNames.end(), w.phase);
    const size_t k = it - phaseNames.begin();
    if (it == phaseNames.end()) phaseNames.push_back(w.phase), phaseSum.push_back(0), phaseN.push_back(0);
    phaseSum[k] += w.gap * w.gap, phaseN[k] += 1;
  }
  for (size_t k = 0; k < phaseNames.size(); ++k) out.phases.push_back({phaseNames[k], std::sqrt(phaseSum[k] / phaseN[k])});
  auto larger = [](const auto& a, const auto& b) { return a.second > b.second; };
  std::stable_sort(out.phases.begin(), out.phases.end(), larger);
  std::stable_sort(out.points.begin(), out.points.end(), larger);

  // Shape: the residual of the segment strains on the library (STLSQ)
  std::vector<int> seg;
  for (size_t c = 0; c < obs.names.size(); ++c)
    if (obs.names[c].rfind("segmentStrain", 0) == 0) seg.push_back(static_cast<int>(c));
  const size_t nt = obs.time.size(), ns = seg.size();
  if (ns < 3 || nt < 4) return out;
  const std::vector<std::vector<double>> m = modelAtData(obs, residualModel, offset);
  std::vector<double> tau(nt);
  for (size_t i = 0; i < nt; ++i) tau[i] = obs.time[i] - offset;
  const std::vector<std::vector<double>> g = timeTerms(tau, schedule);
  const std::vector<Pattern> pat = patterns(static_cast<int>(ns));
  const int np = static_cast<int>(pat.size()), numTerms = kNumTimeTerms * np;
  Eigen::MatrixXd X(nt * ns, numTerms);
  Eigen::VectorXd r(nt * ns);
  for (size_t j = 0; j < ns; ++j) {
    const int c = seg[j];
    const int k = std::stoi(obs.names[c].substr(13));
    const double theta = 2 * M_PI * (k + 0.5) / static_cast<double>(ns);
    for (size_t i = 0; i < nt; ++i) {
      const size_t row = j * nt + i;
      r(row) = (obs.values[c][i] - m[c][i]) / obs.sigma[c];
      for (int a = 0; a < kNumTimeTerms; ++a)
        for (int h = 0; h < np; ++h) X(row, a * np + h) = g[a][i] * pat[h].at(theta);
    }
  }
  const double rr = r.squaredNorm();
  if (!(rr > 0)) return out;
  std::vector<int> keep;
  for (int j = 0; j < numTerms; ++j)
    if (X.col(j).squaredNorm() > 0) keep.push_back(j);
  Eigen::VectorXd beta;
  std::vector<std::string> described;  // describeTerm of out.terms, in their order
  for (int pass = 0; pass < numTerms && !keep.empty(); ++pass) {
    Eigen::MatrixXd Xk(X.rows(), keep.size());
    for (size_t j = 0; j < keep.size(); ++j) Xk.col(j) = X.col(keep[j]);
    beta = Xk.colPivHouseholderQr().solve(r);
    std::vector<double> share(keep.size());
    std::vector<int> next;
    for (size_t j = 0; j < keep.size(); ++j) {
      share[j] = beta(j) * beta(j) * Xk.col(j).squaredNorm() / rr;
      if (share[j] >= minShare) next.push_back(keep[j]);
    }
    if (next.size() == keep.size()) {  // converged: the terms, largest share first
      out.explained = 1 - (r - Xk * beta).squaredNorm() / rr;
      std::vector<size_t> order(keep.size());
      for (size_t j = 0; j < order.size(); ++j) order[j] = j;
      std::stable_sort(order.begin(), order.end(), [&share](size_t a, size_t b) { return share[a] > share[b]; });
      for (size_t j : order) {
        const Pattern& p = pat[keep[j] % np];
        out.terms.push_back({kTimeTerms[keep[j] / np], p.name(), !p.symmetric(), beta(j), share[j]});
        described.push_back(describeTerm(out.terms.back(), p));
        if (!p.symmetric()) out.asymmetricShare += share[j];
      }
      break;
    }
    keep = next;
  }
  std::ostringstream h;
  if (out.terms.empty()) {
    h << "no term of the library explains " << minShare * 100 << " % of the residual";
  } else {
    h << "the residual is mostly " << described[0] << " ("
      << std::lround(100 * out.terms[0].share) << " % of it)";
    if (out.terms.size() > 1)
      h << "; then " << described[1] << " ("
        << std::lround(100 * out.terms[1].share) << " %)";
    if (out.asymmetricShare > 0)
      h << "; " << std::lround(100 * out.asymmetricShare)
        << " % in patterns no catalogue effect makes (antisymmetric: an asymmetric load or material)";
  }
  if (!out.phases.empty()) h << "; largest in the phase " << out.phases[0].first;
  if (!out.points.empty()) h << ", at " << out.points[0].first;
  out.hint = h.str();
  return out;
}

}  // namespace modelGap
