// render::applyFrameFaults: each fault does what [faults] says, only in its time window, and the same
// (seed, frame index) always gives the same frame.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lightnav/render/frame_faults.h"

using namespace lightnav;

namespace {

// 80 x 60, depth 1.5 m everywhere; colour: red varies along rows (vertical stripes 4 px wide), green
// along columns only, blue constant.
render::RgbdFrame testFrame(double t, std::uint64_t index) {
  render::RgbdFrame f;
  f.intrinsics = {80, 60, 70, 70, 39.5, 29.5};
  f.timestamp = t;
  f.index = index;
  f.rgb.resize(80 * 60 * 3);
  f.depth_mm.assign(80 * 60, 1500);
  for (int r = 0; r < 60; ++r)
    for (int c = 0; c < 80; ++c) {
      std::uint8_t* p = &f.rgb[(std::size_t(r) * 80 + c) * 3];
      p[0] = (c / 4) % 2 ? 200 : 40;
      p[1] = std::uint8_t(3 * r);
      p[2] = 100;
    }
  return f;
}

std::size_t zeroDepth(const render::RgbdFrame& f) { return std::size_t(std::count(f.depth_mm.begin(), f.depth_mm.end(), 0)); }

}  // namespace

TEST(FrameFaults, NoFaultLeavesTheFrameAlone) {
  render::RgbdFrame f = testFrame(1.0, 3);
  const render::RgbdFrame before = f;
  EXPECT_TRUE(render::applyFrameFaults(world::FaultSpec{}, 1, f));
  EXPECT_EQ(f.rgb, before.rgb);
  EXPECT_EQ(f.depth_mm, before.depth_mm);
}

TEST(FrameFaults, DropWindowLosesExactlyTheFramesInside) {
  world::FaultSpec spec;
  spec.drop_window = world::TimeWindow{2.0, 3.0};
  for (int i = 0; i < 150; ++i) {
    const double t = i / 30.0;
    render::RgbdFrame f = testFrame(t, std::uint64_t(i));
    EXPECT_EQ(render::applyFrameFaults(spec, 1, f), !(t >= 2.0 && t < 3.0)) << t;
  }
}

TEST(FrameFaults, DropProbabilityIsMetAndDeterministicPerFrame) {
  world::FaultSpec spec;
  spec.drop_probability = 0.3;
  const int n = 3000;
  int dropped = 0, sameAcrossSeeds = 0;
  for (int i = 0; i < n; ++i) {
    render::RgbdFrame a = testFrame(0, std::uint64_t(i)), b = testFrame(5, std::uint64_t(i)), c = testFrame(0, std::uint64_t(i));
    const bool kept = render::applyFrameFaults(spec, 11, a);
    EXPECT_EQ(render::applyFrameFaults(spec, 11, b), kept);  // the frame's index decides, not the call order
    sameAcrossSeeds += render::applyFrameFaults(spec, 12, c) == kept;
    dropped += kept ? 0 : 1;
  }
  const double sigma = std::sqrt(n * 0.3 * 0.7);
  EXPECT_NEAR(dropped, 0.3 * n, 4 * sigma);
  EXPECT_LT(sameAcrossSeeds, n * 0.7);  // another seed, another pattern (0.58 n expected)
}

TEST(FrameFaults, DepthHolesCoverTheFractionInBlobsFromTheirTime) {
  world::FaultSpec spec;
  spec.depth_hole_fraction = 0.25;
  spec.depth_hole_radius_px = 6;
  spec.depth_holes_from = 2.0;
  render::RgbdFrame early = testFrame(1.9, 4);
  ASSERT_TRUE(render::applyFrameFaults(spec, 1, early));
  EXPECT_EQ(zeroDepth(early), 0u);
  render::RgbdFrame f = testFrame(2.0, 4);
  const auto rgbBefore = f.rgb;
  ASSERT_TRUE(render::applyFrameFaults(spec, 1, f));
  EXPECT_EQ(zeroDepth(f), std::size_t(0.25 * 80 * 60));
  EXPECT_EQ(f.rgb, rgbBefore);  // depth only
  // Blobs, not salt: most holes are inside a hole (all four neighbours zero as well); scattered
  // pixels would have all four zero with probability 0.25^4.
  int interior = 0;
  for (int r = 1; r < 59; ++r)
    for (int c = 1; c < 79; ++c)
      interior += f.depthAt(c, r) == 0 && f.depthAt(c - 1, r) == 0 && f.depthAt(c + 1, r) == 0 &&
                  f.depthAt(c, r - 1) == 0 && f.depthAt(c, r + 1) == 0;
  EXPECT_GT(interior, int(0.5 * zeroDepth(f)));
  render::RgbdFrame again = testFrame(2.0, 4), other = testFrame(2.0, 5);
  render::applyFrameFaults(spec, 1, again);
  render::applyFrameFaults(spec, 1, other);
  EXPECT_EQ(again.depth_mm, f.depth_mm);
  EXPECT_NE(other.depth_mm, f.depth_mm);
}

TEST(FrameFaults, MotionBlurSmearsAlongRowsInItsWindow) {
  world::FaultSpec spec;
  spec.blur_length_px = 9;
  spec.blur_window = {1.0, 2.0};
  render::RgbdFrame outside = testFrame(2.0, 0);
  const auto sharp = outside.rgb;
  render::applyFrameFaults(spec, 1, outside);
  EXPECT_EQ(outside.rgb, sharp);
  render::RgbdFrame f = testFrame(1.5, 0);
  render::applyFrameFaults(spec, 1, f);
  double sharpStep = 0, blurStep = 0;
  for (int r = 0; r < 60; ++r)
    for (int c = 10; c < 70; ++c) {
      sharpStep += std::abs(int(outside.rgbAt(c + 1, r)[0]) - int(outside.rgbAt(c, r)[0]));
      blurStep += std::abs(int(f.rgbAt(c + 1, r)[0]) - int(f.rgbAt(c, r)[0]));
      // Constant along a row: green and blue stay exactly as they were.
      EXPECT_EQ(f.rgbAt(c, r)[1], outside.rgbAt(c, r)[1]);
      EXPECT_EQ(f.rgbAt(c, r)[2], 100);
    }
  EXPECT_LT(blurStep, 0.4 * sharpStep);
  EXPECT_EQ(f.depth_mm, testFrame(1.5, 0).depth_mm);
}

TEST(FrameFaults, LightingGainAndOffsetSaturateFromTheirTime) {
  world::FaultSpec spec;
  spec.light_gain = 1.5;
  spec.light_offset = 10;
  spec.light_from = 3.0;
  render::RgbdFrame before = testFrame(2.9, 0);
  const auto original = before.rgb;
  render::applyFrameFaults(spec, 1, before);
  EXPECT_EQ(before.rgb, original);
  render::RgbdFrame f = testFrame(3.0, 0);
  render::applyFrameFaults(spec, 1, f);
  // Rounded to nearest, ties to even (OpenCV's saturate_cast), clamped at 255.
  for (std::size_t i = 0; i < f.rgb.size(); ++i)
    ASSERT_EQ(int(f.rgb[i]), std::min(255, int(std::nearbyint(1.5 * original[i] + 10)))) << i;
}
