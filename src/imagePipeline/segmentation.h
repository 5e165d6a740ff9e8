// Segmentation of the spheroid in one camera frame: the outline (sub-pixel)
// of the largest closed region that is not a channel wall, or a reason why
// there is none. Never invents an outline.
//
// Steps (segmentFrame):
//  1. signal = background - frame (dark object; frame - background for a
//     bright one) if a background frame is given, else -frame (frame):
//     the object is HIGH in the signal;
//  2. usable pixels = the channel mask (non-zero) minus the given wall lines,
//     inside the region of interest;
//  3. threshold: Otsu (1979) on the histogram of the usable pixels, or
//     adaptive (Gaussian-weighted local mean + offset, cv::adaptiveThreshold);
//  4. automatic walls (optional): image ROWS (the channel runs along u, the
//     image horizontal) whose usable pixels are foreground over at least
//     wallFraction of the frame width are a wall, removed from the usable
//     pixels; then the threshold is recomputed without them;
//  5. "no object" tests: the usable grey levels must be bimodal, with the
//     separation D = (m1 - m0) / sqrt((s0^2 + s1^2) / 2) of the Otsu classes
//     (Ashman's D) at least minSeparation (pure noise: D ~ 2.7, a linear
//     background ramp: 3.5; a spheroid at 5 % noise: D > 10); the largest
//     region at least minArea pixels;
//  6. morphological opening then closing (elliptic element, morphRadius),
//     holes filled (outer contours only);
//  7. the largest region whose bounding box does not span the frame (an
//     unmasked wall) and which does not touch the frame border (an outline
//     cut by the field of view is refused); regions may touch the mask or
//     the walls: their outline follows the wall line there;
//  8. sub-pixel refinement (contourRefinement.h) on the signal blurred with
//     a Gaussian of preBlur pixels.
// Cost per frame: printed by bench/imagePipelineBench (README.md, "Speed").
#ifndef IMAGEPIPELINE_SEGMENTATION_H
#define IMAGEPIPELINE_SEGMENTATION_H

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "contourRefinement.h"
#include "outlineStrain.h"

namespace image {

enum class Polarity { Dark, Bright };          // object darker / brighter than background
enum class ThresholdMethod { Otsu, Adaptive };

// A straight channel wall: the segment a-b (pixel coordinates, corner
// convention) widened by halfWidth pixels on both sides, unusable.
struct WallLine {
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
  double halfWidth = 1;
};

struct SegmentationOptions {
  Polarity polarity = Polarity::Dark;
  ThresholdMethod method = ThresholdMethod::Otsu;
  int adaptiveBlock = 101;       // [px] odd >= 3: adaptive neighbourhood (wider than the edge blur)
  double adaptiveOffset = 0.25;  // [-] fraction of the Otsu class separation m1 - m0
  int morphRadius = 2;           // [px] opening/closing radius, 0 = none
  double minArea = 100;          // [px^2]
  double minSeparation = 5;      // [-] Ashman's D of the two grey-level classes
  bool autoWalls = true;         // detect horizontal walls (rows)
  double wallFraction = 0.9;     // [-] of the frame width
  bool refine = true;            // sub-pixel outline (else the pixel-centre chain)
  double preBlur = 1.0;          // [px] Gaussian sigma before refinement, 0 = none
  RefinementOptions refinement;
};
// InputError naming the option (its command-line flag) and what is allowed.
void checkOptions(const SegmentationOptions& opt);

// What is fixed for a whole sequence.
struct FrameContext {
  cv::Mat background;            // CV_32F, or empty
  cv::Mat mask;                  // CV_8U, non-zero = usable (channel interior), or empty
  cv::Rect roi;                  // empty = the whole frame
  std::vector<WallLine> walls;
  // Filled by prepare(): mask minus walls, 0/255, full frame.
  cv::Mat usable;
  // Checks sizes against a frame (InputError naming the mask/background)
  // and builds `usable`.
  void prepare(const cv::Size& frameSize);
};

struct Segmentation {
  bool ok = false;
  std::string reason;            // why there is no outline (ok == false)
  dpd::Polygon2 outline;         // sub-pixel, pixel coordinates (corner convention), frame
  dpd::Polygon2 pixelOutline;    // boundary-pixel centres, the same convention
  double threshold = 0;          // in signal units
  double separation = 0;         // Ashman's D
  double contrast = 0;           // m1 - m0 (signal units)
  int wallRows = 0;              // rows removed as walls
  RefinementStats refinement;
};

// grey: CV_32F (readGreyFrame). ctx must have been prepared for its size.
Segmentation segmentFrame(const cv::Mat& grey, const FrameContext& ctx,
                          const SegmentationOptions& opt);

}  // namespace image

#endif
