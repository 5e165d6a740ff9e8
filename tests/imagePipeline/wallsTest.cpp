// A spheroid squeezed against the channel walls: the walls are drawn (dark,
// like the spheroid, so the two merge in the threshold), and the outline
// must be that of the spheroid clipped to the channel, whether the walls are
// given as a mask image, as straight wall lines, or found automatically.
#include <gtest/gtest.h>

#include <cstdio>

#include "imagePipelineTestHelpers.h"
#include "imageSequence.h"

using namespace image;
using imageTest::ellipse;

namespace {

struct WallCase {
  RenderOptions ro;
  std::vector<cv::Mat> frames;
  std::vector<dpd::OutlineStrain> exact;
};

// Channel of height 180 px between v = 166 and 346 um (rows 166..345); the
// ellipses are 200 px and more tall: both walls cut them.
WallCase makeCase() {
  WallCase w;
  w.ro = imageTest::standardRender();
  w.ro.walls = true;
  w.ro.wallLow = 166e-6, w.ro.wallHigh = 346e-6, w.ro.wallThickness = 12e-6;
  const Eigen::Vector2d c(250.6e-6, 255.4e-6);
  dpd::OutlineStrainTracker tr;
  const std::vector<std::pair<double, double>> ab = {{100, 100}, {115, 103}, {135, 104}};
  for (std::size_t i = 0; i < ab.size(); ++i) {
    const dpd::Polygon2 e = ellipse(c, ab[i].first * 1e-6, ab[i].second * 1e-6);
    const dpd::Polygon2 clipped = imageTest::clipToChannel(e, w.ro.wallLow, w.ro.wallHigh);
    if (i == 0) tr.setReference(clipped);
    w.exact.push_back(tr.measure(clipped));
    w.frames.push_back(imageTest::asFloat(renderFrame({e}, w.ro, i)));
  }
  return w;
}

// The criteria (mean strain within 0.5 % strain, centroid within a
// pixel), the area within 1 %, the perimeter within 0.5 % and the outline
// inside the channel. Without a background frame the walls' own blur
// darkens the wedge between spheroid and wall, which the outline partly
// includes at each contact corner: the perimeter comes out long (printed;
// src/imagePipeline/README.md, "Accuracy"), close to the bound; subtract a
// background frame where the perimeter itself matters.
void check(const WallCase& w, const std::vector<FrameResult>& res, const char* how) {
  for (std::size_t i = 0; i < w.exact.size(); ++i) {
    ASSERT_TRUE(res[i].ok) << how << " frame " << i << ": " << res[i].reason;
    const auto& m = res[i].strain;
    const auto& e = w.exact[i];
    std::printf("  %s frame %zu: area error %+.3f %%, perimeter %+.3f %%, mean strain %.5f "
                "(exact %.5f), centroid error %.3f px, contact vertices %d\n",
                how, i, 100 * (m.projectedArea / e.projectedArea - 1),
                100 * (m.perimeter / e.perimeter - 1), m.meanStrain, e.meanStrain,
                (m.centroid - e.centroid).norm() / 1e-6, res[i].segmentation.refinement.contact);
    EXPECT_NEAR(m.projectedArea / e.projectedArea, 1, 0.01) << how << " frame " << i;
    EXPECT_NEAR(m.perimeter / e.perimeter, 1, 0.005) << how << " frame " << i;
    EXPECT_NEAR(m.meanStrain, e.meanStrain, 0.005) << how << " frame " << i;
    EXPECT_LT((m.centroid - e.centroid).norm(), 1e-6) << how << " frame " << i;
    EXPECT_GT(res[i].segmentation.refinement.contact, 0) << how << " frame " << i;

    // The outline stays in the channel (within half a pixel).
    for (const auto& p : res[i].outline) {
      EXPECT_GT(p.y(), w.ro.wallLow - 0.5e-6);
      EXPECT_LT(p.y(), w.ro.wallHigh + 0.5e-6);
    }
  }
}

}  // namespace

TEST(ImagePipelineWalls, TouchingWallsWithMask) {
  const WallCase w = makeCase();
  FrameContext ctx;
  ctx.mask = channelMask(w.ro);
  ctx.prepare(w.frames[0].size());
  SegmentationOptions so;
  so.autoWalls = false;
  check(w, measureFrames(w.frames, ctx, so, w.ro.geometry, 10), "mask");
}

// With a background frame (the empty channel, its own noise) subtracted.
TEST(ImagePipelineWalls, TouchingWallsWithMaskAndBackground) {
  const WallCase w = makeCase();
  FrameContext ctx;
  ctx.mask = channelMask(w.ro);
  ctx.background = imageTest::asFloat(renderFrame({}, w.ro, 99));
  ctx.prepare(w.frames[0].size());
  SegmentationOptions so;
  so.autoWalls = false;
  check(w, measureFrames(w.frames, ctx, so, w.ro.geometry, 10), "mask+background");
}

TEST(ImagePipelineWalls, TouchingWallsAutomatic) {
  const WallCase w = makeCase();
  FrameContext ctx;
  ctx.prepare(w.frames[0].size());
  check(w, measureFrames(w.frames, ctx, SegmentationOptions{}, w.ro.geometry, 10), "auto");
}

TEST(ImagePipelineWalls, TouchingWallLines) {
  const WallCase w = makeCase();
  FrameContext ctx;
  // Walls in pixel rows: v = 166 um is y = 512 - 166 = 346 px; 12 px thick.
  WallLine lower, upper;
  lower.a = Eigen::Vector2d(-10, 352), lower.b = Eigen::Vector2d(522, 352), lower.halfWidth = 6;
  upper.a = Eigen::Vector2d(-10, 160), upper.b = Eigen::Vector2d(522, 160), upper.halfWidth = 6;
  ctx.walls = {lower, upper};
  ctx.prepare(w.frames[0].size());
  SegmentationOptions so;
  so.autoWalls = false;
  check(w, measureFrames(w.frames, ctx, so, w.ro.geometry, 10), "lines");
}

// Walls neither masked nor detected: the spheroid merges with them, and the
// frame is refused with a message that says what to do - not a wrong outline.
TEST(ImagePipelineWalls, UnmaskedWallsAreRefusedClearly) {
  const WallCase w = makeCase();
  FrameContext ctx;
  ctx.prepare(w.frames[0].size());
  SegmentationOptions so;
  so.autoWalls = false;
  const Segmentation s = segmentFrame(w.frames[1], ctx, so);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.reason.find("--mask"), std::string::npos) << s.reason;
}
