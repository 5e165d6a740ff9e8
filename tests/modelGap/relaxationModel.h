// An analytic "model" for the fit's tests (no DPD): a relaxation
// y = A (1 - exp(-(t - 0.05)/tau)) from t = 0.05 s, whose ModelVariant
// fields carry A (shearModulusFactor) and tau (membraneViscosityFactor,
// x 0.01 s), and noisy data of it with a clock offset.
#ifndef MODELGAP_TEST_RELAXATIONMODEL_H
#define MODELGAP_TEST_RELAXATIONMODEL_H

#include <cmath>
#include <functional>
#include <string>
#include <utility>

#include "counterRng.h"
#include "fit.h"

namespace modelGapTest {

using namespace modelGap;

inline Series relaxation(double A, double tau) {
  Series s;
  s.names = {"strain"};
  s.values.assign(1, {});
  for (int i = 0; i <= 400; ++i) {
    const double t = i * 1e-3;
    s.time.push_back(t);
    s.values[0].push_back(t < 0.05 ? 0.0 : A * (1 - std::exp(-(t - 0.05) / tau)));
  }
  return s;
}

// A in shearModulusFactor, tau in membraneViscosityFactor (x 0.01 s)
inline const ModelFunction model = [](const ModelVariant& v) {
  return relaxation(v.shearModulusFactor, 0.01 * v.membraneViscosityFactor);
};

// `samples` frames every `spacing` s from t = 0.01 s
inline Observations data(double A, double tau, double offset, double sigma, std::uint64_t seed,
                         int samples = 150, double spacing = 2e-3) {
  const dpd::CounterRng rng(seed, 0, 0);
  Observations o;
  o.names = {"strain"};
  o.values.assign(1, {});
  for (int i = 0; i < samples; ++i) {
    const double t = i * spacing + 0.01;
    o.time.push_back(t);
    double y = 0;
    const double tm = t - offset;
    if (tm > 0.05) y = A * (1 - std::exp(-(tm - 0.05) / (0.01 * tau)));
    o.values[0].push_back(y + sigma * rng.gaussian(i, 0));
  }
  o.sigma = {sigma};
  o.sigmaEstimated = {false};
  return o;
}

// A log-scale parameter of initial and nominal value 1 in (lower, upper)
inline FreeParameter logParameter(const std::string& name, double lower, double upper,
                                  std::function<void(ModelVariant&, double)> set) {
  FreeParameter p;
  p.name = name;
  p.initial = 1, p.lower = lower, p.upper = upper, p.nominal = 1, p.logScale = true;
  p.set = std::move(set);
  return p;
}
inline FreeParameter amplitude() {
  return logParameter("A", 0.2, 5, [](ModelVariant& v, double x) { v.shearModulusFactor = x; });
}
inline FreeParameter timeConstant() {
  return logParameter("tau", 0.3, 10, [](ModelVariant& v, double x) { v.membraneViscosityFactor = x; });
}

}  // namespace modelGapTest

#endif
