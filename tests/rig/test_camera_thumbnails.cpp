// The replay's camera thumbnails: each output pixel is the mean of the frame's pixels in its block,
// the aspect ratio is kept, a frame is never enlarged, a frame without colour has none, and one
// thumbnail is kept per quarter second: the first frame at or after each multiple.
#include <gtest/gtest.h>

#include <array>

#include "lightnav/render/rgbd_frame.h"
#include "lightnav/rig/camera_thumbnails.h"

using namespace lightnav;
using lightnav::rig::CameraThumbnail;

namespace {

// A width x height frame whose pixel (c, r) is colour(c, r).
template <class Colour>
render::RgbdFrame frameOf(int width, int height, double t, Colour colour) {
  render::RgbdFrame f;
  f.intrinsics.width = width;
  f.intrinsics.height = height;
  f.timestamp = t;
  f.rgb.resize(std::size_t(width) * height * 3);
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      const std::array<int, 3> px = colour(c, r);
      for (int k = 0; k < 3; ++k) f.rgb[(std::size_t(r) * width + c) * 3 + k] = std::uint8_t(px[k]);
    }
  return f;
}

std::array<int, 3> pixel(const CameraThumbnail& th, int c, int r) {
  const std::uint8_t* p = &th.rgb[(std::size_t(r) * th.width + c) * 3];
  return {p[0], p[1], p[2]};
}

}  // namespace

TEST(CameraThumbnail, EachPixelIsTheMeanOfItsBlock) {
  // 8 x 6, shrunk to 2 wide: 2 x 2 (6 * 2 / 8 = 1.5 rounds to 2), blocks of 4 x 3 pixels.
  const auto f = frameOf(8, 6, 1.5, [](int c, int r) { return std::array<int, 3>{c < 4 ? 200 : 0, 10 * r, 10 * c}; });
  const CameraThumbnail th = rig::makeThumbnail(f, 2);
  ASSERT_EQ(th.width, 2);
  ASSERT_EQ(th.height, 2);
  EXPECT_DOUBLE_EQ(th.t, 1.5);
  // Top left: columns 0-3 (mean 15 of 10c), rows 0-2 (mean 10 of 10r).
  EXPECT_EQ(pixel(th, 0, 0), (std::array<int, 3>{200, 10, 15}));
  EXPECT_EQ(pixel(th, 1, 0), (std::array<int, 3>{0, 10, 55}));
  EXPECT_EQ(pixel(th, 0, 1), (std::array<int, 3>{200, 40, 15}));
  EXPECT_EQ(pixel(th, 1, 1), (std::array<int, 3>{0, 40, 55}));
}

TEST(CameraThumbnail, KeepsTheAspectRatioAndNeverEnlarges) {
  const auto vga = frameOf(640, 480, 0, [](int, int) { return std::array<int, 3>{1, 2, 3}; });
  const CameraThumbnail th = rig::makeThumbnail(vga);
  EXPECT_EQ(th.width, rig::kThumbnailWidth);
  EXPECT_EQ(th.height, rig::kThumbnailWidth * 3 / 4);
  EXPECT_EQ(pixel(th, th.width - 1, th.height - 1), (std::array<int, 3>{1, 2, 3}));
  const auto small = frameOf(40, 30, 0, [](int c, int r) { return std::array<int, 3>{c, r, 0}; });
  const CameraThumbnail same = rig::makeThumbnail(small);
  EXPECT_EQ(same.width, 40);
  EXPECT_EQ(same.height, 30);
  EXPECT_EQ(same.rgb, small.rgb);
}

TEST(CameraThumbnail, AFrameWithoutAWholeColourImageHasNone) {
  auto f = frameOf(64, 48, 0, [](int, int) { return std::array<int, 3>{9, 9, 9}; });
  f.rgb.resize(f.rgb.size() - 3);
  EXPECT_EQ(rig::makeThumbnail(f).width, 0);
  std::vector<CameraThumbnail> kept;
  rig::keepThumbnail(f, kept);
  EXPECT_TRUE(kept.empty());
}

TEST(CameraThumbnail, KeepsTheFirstFrameOfEachQuarterSecond) {
  // Frames at 15 Hz for 1.2 s: 0, 1/15, ..., kept at 0, 4/15 (the first >= 0.25), 8/15, 12/15, 15/15.
  std::vector<CameraThumbnail> kept;
  for (int i = 0; i <= 18; ++i)
    rig::keepThumbnail(frameOf(16, 12, i / 15.0, [](int, int) { return std::array<int, 3>{0, 0, 0}; }), kept);
  ASSERT_EQ(kept.size(), 5u);
  const double expected[] = {0, 4 / 15.0, 8 / 15.0, 12 / 15.0, 15 / 15.0};
  for (std::size_t k = 0; k < kept.size(); ++k) EXPECT_DOUBLE_EQ(kept[k].t, expected[k]) << k;
  // Time on a multiple counts for its own quarter (1 = 4 x 0.25 in binary too; 0.75 = 3 x 0.25).
  std::vector<CameraThumbnail> onMultiples;
  for (double t : {0.0, 0.25, 0.5, 0.75, 0.76})
    rig::keepThumbnail(frameOf(16, 12, t, [](int, int) { return std::array<int, 3>{0, 0, 0}; }), onMultiples);
  EXPECT_EQ(onMultiples.size(), 4u);
}
