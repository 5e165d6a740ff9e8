// Which measurement would separate two candidates (experimentDesign.h).
#include "experimentDesign.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "series.h"

namespace modelGap {

std::vector<Experiment> alternativeExperiments(const CompressionSetup& measured) {
  std::vector<Experiment> e;
  e.push_back({"asMeasured", "the experiment as measured", measured});
  Experiment f2{"forceDouble", "the load's force x 2", measured};
  f2.setup.force *= 2;
  e.push_back(f2);
  Experiment f5{"forceHalf", "the load's force x 1/2", measured};
  f5.setup.force *= 0.5;
  e.push_back(f5);
  Experiment h{"longHold", "the hold three times as long", measured};
  {
    LoadSchedule& s = h.setup.schedule;
    const double shift = 2 * (s.releaseStart - s.loadEnd);
    s.releaseStart += shift, s.releaseEnd += shift, s.endTime += shift;
  }
  e.push_back(h);
  Experiment r{"fastRamp", "the load's ramp three times as fast", measured};
  r.setup.schedule.loadEnd = r.setup.schedule.loadStart + (measured.schedule.loadEnd - measured.schedule.loadStart) / 3;
  e.push_back(r);
  Experiment z{"cameraAlongZ", "a second camera along Z (both loaded axes in view) beside the first", measured};
  z.setup.camera = dpd::Camera::fromDirection(dpd::Vec3::UnitZ(), dpd::Vec3::UnitX());
  e.push_back(z);
  return e;
}

Experiment experimentByName(const CompressionSetup& measured, const std::string& name) {
  std::string names;
  for (const Experiment& e : alternativeExperiments(measured)) {
    if (e.name == name) return e;
    names += " " + e.name;
  }
  throw std::invalid_argument("unknown experiment '" + name + "' (expected one of:" + names + ")");
}

double separation(const Series& a, const Series& b, const std::vector<std::string>& names,
                  const std::vector<double>& sigma, double interval, double maxOffset) {
  Observations o;
  for (double t = a.time.front(); t <= a.time.back() + 1e-12; t += interval) o.time.push_back(t);
  for (size_t c = 0; c < names.size() && c < sigma.size(); ++c) {
    const int k = a.find(names[c]);
    if (k < 0 || b.find(names[c]) < 0 || !(sigma[c] > 0)) continue;
    o.names.push_back(names[c]);
    o.sigma.push_back(sigma[c]);
    o.sigmaEstimated.push_back(false);
    o.values.push_back(resample(a.time, a.values[k], o.time));
  }
  if (o.names.empty()) throw std::invalid_argument("separation: no observable in common");
  return fitOffset([&](double off) { return chiSquare(o, b, off); }, maxOffset, 0.25 * interval).misfit;
}

DesignResult designExperiment(const std::string& a, const ModelVariant& va, const std::string& b,
                              const ModelVariant& vb, const CompressionSetup& measured,
                              const Observations& obs, double overdispersion, double maxOffset,
                              int threads) {
  DesignResult r;
  r.a = a, r.b = b;
  const std::vector<Experiment> ex = alternativeExperiments(measured);
  const double interval = medianInterval(obs.time);
  const double c = std::max(1.0, overdispersion);
  r.rows.resize(ex.size());
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (size_t j = next++; j < ex.size(); j = next++) {
      DesignRow& row = r.rows[j];
      row.experiment = ex[j].name, row.description = ex[j].description;
      try {
        // one step for both candidates: the smaller of their stable ones
        CompressionSetup s = ex[j].setup;
        s.timeStep = std::min(stableTimeStep(s, va), stableTimeStep(s, vb));
        const Series ma = simulateCompression(s, va), mb = simulateCompression(s, vb);
        row.ab = separation(ma, mb, obs.names, obs.sigma, interval, maxOffset);
        row.ba = separation(mb, ma, obs.names, obs.sigma, interval, maxOffset);
        row.expectedDeltaBic = std::min(row.ab, row.ba) / c;
        row.ok = std::isfinite(row.expectedDeltaBic);
        if (!row.ok) row.message = "the separation is not finite";
      } catch (const std::exception& e) {
        row.message = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  // A second camera adds its view to the first's: the evidence of both
  for (DesignRow& row : r.rows)
    if (row.experiment == "cameraAlongZ" && row.ok && r.rows[0].ok) {
      row.ab += r.rows[0].ab, row.ba += r.rows[0].ba;
      row.expectedDeltaBic = std::min(row.ab, row.ba) / c;
    }
  for (size_t j = 0; j < r.rows.size(); ++j)
    if (r.rows[j].ok && (r.best < 0 || r.rows[j].expectedDeltaBic > r.rows[r.best].expectedDeltaBic))
      r.best = static_cast<int>(j);
  return r;
}

}  // namespace modelGap
