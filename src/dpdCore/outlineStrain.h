// The paper's camera strain (sec. 3, figs. 5-6): N = 10 points on the
// outline of the spheroid seen by the camera, and the engineering strain of
// the outline segments between them relative to the first frame.
//
// Works on a PLAIN 2-D closed polygon (the silhouette of the DPD shell, see
// silhouette.h, or a boundary traced from an experimental image), so the
// simulation and the image pipeline measure the same quantity the same way.
//
// Method (the paper is terse: "ten equidistant points are placed on the
// boundary ... the distance between these points also changes"; we fix it):
// - The outline is made counter-clockwise (a clockwise input is reversed);
//   a repeated closing point (last == first) is dropped.
// - Points k = 0..N-1 sit at polar angles phi_k = phi_0 + 2 pi k / N about the
//   outline's AREA centroid (of the current frame), phi_0 = the angle of
//   referenceDirection (default +u). Point k is where the ray from the
//   centroid at phi_k crosses the outline; if it crosses several times (an
//   outline that is not star-shaped about its centroid) the OUTERMOST
//   crossing is taken. The angles are fixed, so point k keeps its identity
//   from frame to frame. On a circle the points are equidistant, which is
//   the paper's "ten equidistant points" at t = 0.
// - Segment k = the arc of the outline from point k to point k+1 (mod N),
//   counter-clockwise, measured along the polygon: sum_k L_k = perimeter.
//   (The outermost crossings of rays at increasing angle are met in
//   counter-clockwise order along any simple outline, so the arcs do not
//   overlap; a self-intersecting polygon can break this: InputError.)
// - Segment strain e_k = L_k / L_k(ref) - 1 (engineering strain, the paper's
//   "ratio of instantaneous length after deformation to the initial length",
//   minus one), mean strain = (1/N) sum_k e_k. If the reference segments are
//   equal (a circular reference outline), the mean strain equals the
//   perimeter strain P / P(ref) - 1; in general it weights short reference
//   segments more. Both are returned, and the chord (straight-line) strains
//   between consecutive points for comparison with the paper's wording.
// Errors: fewer than 3 distinct points, NaN/Inf, zero area, numPoints < 3, a
// ray that misses the outline (centroid outside it) -> InputError.
//
// Cost: O(N M) for M polygon vertices (10 rays x all edges), no allocation
// beyond the returned vectors. Timing: bench/setUpBench (with the
// silhouette).
#ifndef DPDCORE_OUTLINESTRAIN_H
#define DPDCORE_OUTLINESTRAIN_H

#include <Eigen/Core>
#include <vector>

#include "types.h"

namespace dpd {

// A closed 2-D polygon (u, v) coordinates; the last vertex joins the first.
using Polygon2 = std::vector<Eigen::Vector2d>;

// Shoelace formula: positive for counter-clockwise.
double polygonSignedArea(const Polygon2& poly);
double polygonPerimeter(const Polygon2& poly);
// Area centroid (1/(6A)) sum (p_i + p_i+1)(p_i x p_i+1), computed about the
// first vertex to avoid cancellation. InputError if the area is zero.
Eigen::Vector2d polygonCentroid(const Polygon2& poly);

struct OutlineStrainOptions {
  int numPoints = 10;                                           // paper: ten
  Eigen::Vector2d referenceDirection = Eigen::Vector2d(1, 0);   // phi_0 (+u axis)
};

// The N points of one frame and the outline lengths between them.
struct OutlineSample {
  std::vector<Eigen::Vector2d> points;  // point k at polar angle phi_k
  std::vector<double> arcPosition;      // arc length of point k from polygon vertex 0 (CCW)
  std::vector<double> segmentLengths;   // arc from point k to point k+1 (CCW)
  std::vector<double> chordLengths;     // |point k+1 - point k|
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // area centroid
  double area = 0;                      // enclosed (projected) area, > 0
  double perimeter = 0;
};

// Places the points (see the method above). Throws InputError (see above).
OutlineSample sampleOutline(const Polygon2& boundary, const OutlineStrainOptions& opt = {});

struct OutlineStrain {
  std::vector<Eigen::Vector2d> points;
  std::vector<double> segmentLengths;
  std::vector<double> segmentStrains;   // L_k / L_k(ref) - 1
  double meanStrain = 0;                // mean of segmentStrains
  double perimeterStrain = 0;           // P / P(ref) - 1
  std::vector<double> chordLengths;
  double meanChordStrain = 0;           // mean of chord_k / chord_k(ref) - 1
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  double projectedArea = 0;
  double perimeter = 0;
};

// Holds the reference (first-frame) segment lengths. Usage:
//   OutlineStrainTracker tracker;             // 10 points from +u
//   tracker.setReference(silhouette(mesh0, camera));
//   OutlineStrain s = tracker.measure(silhouette(mesh, camera));
class OutlineStrainTracker {
 public:
  explicit OutlineStrainTracker(const OutlineStrainOptions& opt = {});

  // Samples the reference outline and stores its lengths.
  void setReference(const Polygon2& boundary);
  // For a restart: the lengths saved from referenceSegmentLengths(),
  // referenceChordLengths() (numPoints each, all > 0) and
  // referencePerimeter(). InputError otherwise.
  void setReferenceLengths(const std::vector<double>& segmentLengths,
                           const std::vector<double>& chordLengths, double perimeter);
  bool hasReference() const { return !refSegments_.empty(); }
  const std::vector<double>& referenceSegmentLengths() const { return refSegments_; }
  const std::vector<double>& referenceChordLengths() const { return refChords_; }
  double referencePerimeter() const { return refPerimeter_; }
  const OutlineStrainOptions& options() const { return opt_; }

  // Strains of this frame. InputError if no reference has been set.
  OutlineStrain measure(const Polygon2& boundary) const;

 private:
  OutlineStrainOptions opt_;
  std::vector<double> refSegments_, refChords_;
  double refPerimeter_ = 0;
};

}  // namespace dpd

#endif
