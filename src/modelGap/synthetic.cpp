#include "synthetic.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>

#include "counterRng.h"
#include "meshIO.h"

namespace modelGap {

namespace {
// The unit a synthetic column is written in (dataTable.h reads it back)
std::string unitOf(const std::string& column) {
  Dimension d = Dimension::Strain;
  columnDimension(column, d);
  switch (d) {
    case Dimension::Length: return "um";
    case Dimension::Area: return "um2";
    case Dimension::Volume: return "um3";
    case Dimension::Time: return "s";
    default: return "-";
  }
}
}  // namespace

CompressionSetup smallShellSetup(int nv, std::uint64_t seed) {
  CompressionSetup s;
  s.physical.diameter = 80e-6;
  s.physical.d0Model = 80;
  s.physical.numVertices = nv;
  s.physical.hasCore = false;
  s.physical.shellSurfaceDensity = kSmallShellSurfaceDensity;
  s.options.seed = seed;
  s.force = 560e-12;
  return s;
}

DataTable syntheticData(const CompressionSetup& fine, const ModelVariant& hidden,
                        const SyntheticOptions& opt, std::vector<double>* sigmaOut) {
  return syntheticDataFrom(simulateCompression(fine, hidden), fine.numPoints, opt, sigmaOut);
}

DataTable syntheticDataFrom(const Series& s, int numPoints, const SyntheticOptions& opt,
                            std::vector<double>* sigmaOut) {
  if (sigmaOut) sigmaOut->clear();
  std::vector<std::string> cols = opt.columns;
  if (cols.empty()) {
    cols.push_back("strain");
    for (int k = 0; k < numPoints; ++k) cols.push_back("segmentStrain" + std::to_string(k));
    cols.push_back("projectedArea");
  }
  DataTable t;
  t.file = "synthetic";
  t.names = {"time"};
  t.units = {"s"};
  t.cols.push_back({});
  for (double x : s.time) t.cols[0].push_back(x + opt.clockOffset);
  const std::vector<double>& e = s.values[s.find("strain")];
  const auto mm = std::minmax_element(e.begin(), e.end());
  const double strainRange = *mm.second - *mm.first;
  const dpd::CounterRng rng(opt.noiseSeed, 0, 0);
  for (size_t c = 0; c < cols.size(); ++c) {
    const int k = s.find(cols[c]);
    if (k < 0) throw std::invalid_argument("synthetic data: no model output '" + cols[c] + "'");
    const std::vector<double>& y = s.values[k];
    const bool isStrain = cols[c].find("train") != std::string::npos;
    const auto m2 = std::minmax_element(y.begin(), y.end());
    Dimension d = Dimension::Strain;
    const bool isPosition = columnDimension(cols[c], d) && d == Dimension::Length;
    const double sigma = isPosition && opt.positionNoise >= 0
                             ? opt.positionNoise
                             : opt.noiseFraction * (isStrain ? strainRange : *m2.second - *m2.first);
    if (sigmaOut) sigmaOut->push_back(sigma);
    std::vector<double> v(y.size());
    for (size_t i = 0; i < y.size(); ++i)
      v[i] = y[i] + sigma * rng.gaussian(static_cast<int>(i), static_cast<int>(c));
    t.names.push_back(cols[c]);
    t.units.push_back(unitOf(cols[c]));
    t.cols.push_back(v);
  }
  return t;
}

namespace {
std::string shapeFileName(int i) {
  char name[32];
  std::snprintf(name, sizeof name, "shell_%04d.off", i);
  return name;
}
}  // namespace

ShapeSeriesWriter::ShapeSeriesWriter(const std::string& dir, double clockOffset)
    : dir_(dir), clockOffset_(clockOffset) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw dpd::InputError(dir + ": cannot create the shapes' folder (" + ec.message() + ")");
}

void ShapeSeriesWriter::write(double time, const dpd::TriMesh& shell) {
  dpd::writeOFF(shell, dir_ + "/" + shapeFileName(numFrames()));
  times_.push_back(time + clockOffset_);
}

void ShapeSeriesWriter::finish() const {
  const std::string path = dir_ + "/shell.series";
  std::ofstream out(path);
  out << std::setprecision(12);
  out << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
  for (int i = 0; i < numFrames(); ++i)
    out << "    { \"name\" : \"" << shapeFileName(i) << "\", \"time\" : " << times_[i] << " }"
        << (i + 1 < numFrames() ? "," : "") << "\n";
  out << "  ]\n}\n";
  if (!out) throw dpd::InputError(path + ": cannot write");
}

}  // namespace modelGap
