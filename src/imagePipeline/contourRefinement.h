// Sub-pixel outline from the boundary-pixel chain of a segmented region.
//
// Why: the chain of boundary-pixel centres (cv::findContours) is a staircase
// half a pixel inside the true edge; its length overestimates the perimeter
// by several per cent and the bias depends on the orientation of the edge,
// so it does NOT cancel exactly in the strain relative to the first frame
// when the shape changes (README.md, "Accuracy"; printed by
// tests/imagePipeline/ellipseFramesTest.cpp). The grey levels hold the
// edge to a fraction of a pixel:
//
// Method, for every chain vertex p (pixel centre):
//  1. outward normal n from the chord p(i+k) - p(i-k) of the chain (k = 3);
//  2. grey profile g(s) = signal(p + s n), s in [-h, h] every 0.5 px,
//     bilinear interpolation in the (slightly blurred) signal image;
//  3. local level = (inside plateau + outside plateau) / 2, the plateaus the
//     means of g over the first and last 1.5 px of the profile: the 50 %
//     point of a blurred step, robust to an uneven background;
//  4. the crossing g = level nearest to s = +0.5 px (where the edge of the
//     boundary pixel is) by linear interpolation: p' = p + s* n;
//  5. vertices whose outer profile runs into unusable pixels (a channel
//     wall, the mask) are CONTACT vertices: they go to the last usable
//     sample, i.e. onto the wall line to within a quarter pixel;
//  6. Gaussian smoothing of the positions along the chain (sigma in
//     vertices, ~ pixels) against the noise; on a circle of radius R it
//     shrinks the outline by sigma^2 / (2 R), 1e-4 R for sigma = 1.5 px,
//     R = 100 px.
// A vertex without a clean crossing keeps p + 0.5 n (counted "unrefined").
#ifndef IMAGEPIPELINE_CONTOURREFINEMENT_H
#define IMAGEPIPELINE_CONTOURREFINEMENT_H

#include <opencv2/core.hpp>
#include <vector>

#include "outlineStrain.h"

namespace image {

struct RefinementOptions {
  double edgeHalfWidth = 5;   // h [px]: larger than the edge blur (~2.5 sigma of a Gaussian blur)
  double smoothing = 1.5;     // [vertices] Gaussian along the outline, 0 = none
  int tangentSpan = 3;        // k [vertices]
};

struct RefinementStats {
  int refined = 0, contact = 0, unrefined = 0;
};

// chain: the boundary pixels (column, row) of a closed region, in order.
// signal: CV_32F, object brighter than background (the segmentation's
// signal). usable: CV_8U (0 = unusable) of the same size, or empty.
// minStep: a profile whose inside - outside plateau difference is below it
// is not an edge (unrefined). Returns the outline in pixel coordinates,
// corner convention (imageGeometry.h).
dpd::Polygon2 refineContour(const std::vector<cv::Point>& chain, const cv::Mat& signal,
                            const cv::Mat& usable, double minStep,
                            const RefinementOptions& opt, RefinementStats* stats = nullptr);

// The chain as a polygon of pixel centres (corner convention), unrefined.
dpd::Polygon2 pixelChain(const std::vector<cv::Point>& chain);

}  // namespace image

#endif
