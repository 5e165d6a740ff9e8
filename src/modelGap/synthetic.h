// Synthetic "measured" data with a hidden effect (issue 7, "Proof on
// hidden effects"): the compression experiment run by the full model with
// one effect on, then degraded as real data are:
//   - a finer shell than the workflow's model (numVertices of the setup
//     passed here, e.g. 642 against the model's 162);
//   - a different seed;
//   - the camera strain measured from the outline (compressionModel.h);
//   - Gaussian noise of noiseFraction x the range of the mean strain on
//     every strain column (independent per column and frame, the
//     image-tracking error of each segment), and of noiseFraction x its
//     own range on the other columns;
//   - a clock offset: the data's time = the model's time + clockOffset,
//     sampled at its own interval.
// Noise from a counter-based generator (dpd::CounterRng), reproducible
// for a seed.
#ifndef MODELGAP_SYNTHETIC_H
#define MODELGAP_SYNTHETIC_H

#include <cstdint>

#include "compressionModel.h"
#include "dataTable.h"

namespace modelGap {

struct SyntheticOptions {
  double noiseFraction = 0.02;
  double clockOffset = 0.004;   // [s]
  std::uint64_t noiseSeed = 7;
  // [m] noise of the position columns (the camera's tracking of the
  // centroid, about a pixel); < 0: noiseFraction x the column's range
  double positionNoise = -1;
  std::vector<std::string> columns = {};  // empty: strain, segmentStrain*, projectedArea
};

// The small shell of the proof and its tests: 80 um, no core, the paper's
// material, 560 pN per side, nv vertices. Its mass is one surface density
// at every nv (so that the shells converge with nv, tests/dpdCore/
// shellConvergenceTest.cpp): one model mass per vertex of the 642-vertex
// shell, kSmallShellSurfaceDensity = 642/(pi 80^2), 4.2 x the default
// density of the paper's shell (one per vertex at 1940 vertices of 286 um).
// Why not the default: the proof's data and fine fits run on 642 vertices,
// and the default's lighter vertices halve the stable step there (the 7
// hidden-effect tests went from 160 to 270 s of CPU each, past issue 7's
// 10 minutes in CI); the inertia this leaves is the same on every shell.
constexpr double kSmallShellSurfaceDensity = 642.0/(3.14159265358979323846*80.0*80.0);
CompressionSetup smallShellSetup(int nv, std::uint64_t seed);

DataTable syntheticData(const CompressionSetup& fine, const ModelVariant& hidden,
                        const SyntheticOptions& opt, std::vector<double>* sigma = nullptr);
// The same from a model series already run (numPoints outline points);
// sigma (if given) receives the noise standard deviation of every data
// column (after time, in the table's order): the KNOWN noise of the data.
DataTable syntheticDataFrom(const Series& s, int numPoints, const SyntheticOptions& opt,
                            std::vector<double>* sigma = nullptr);

// The shapes of a synthetic run as a camera would film them (the input of
// spheroidRenderFrames, src/imagePipeline): CompressionSetup::onSample
// writes dir/shell_<i>.off (metres) at every sample and finish() the
// series dir/shell.series (ParaView's .series JSON: name, time), its time
// the data's, the model's + clockOffset [s]. InputError (dpdCore) if dir
// cannot be written.
class ShapeSeriesWriter {
 public:
  ShapeSeriesWriter(const std::string& dir, double clockOffset);
  void write(double time, const dpd::TriMesh& shell);
  void finish() const;
  int numFrames() const { return static_cast<int>(times_.size()); }
 private:
  std::string dir_;
  double clockOffset_;
  std::vector<double> times_;
};

}  // namespace modelGap

#endif
