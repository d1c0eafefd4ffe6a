// A frame's band scan (mapping/band_scan.h): what it keeps of a depth image, and that the grid
// fuses it at its base's pose.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "lightnav/mapping/band_scan.h"
#include "lightnav/mapping/grid_builder.h"

namespace lightnav::mapping {
namespace {

// A level camera 0.5 m above the floor looking along +x at a wall whose face is 2 m away (z-depth
// 2 m at every pixel), 64 x 48 px.
render::RgbdFrame wallFrame() {
  render::RgbdFrame f;
  f.intrinsics = {64, 48, 50, 50, 31.5, 23.5};
  f.depth_mm.assign(64 * 48, 2000);
  f.sensor_on_car = {0.1, 0.0, 0.5, 0, 0, 0};
  return f;
}

TEST(BandScan, AWallKeepsOnePointPerColumnAndItsDistancePerBin) {
  GridBuilderOptions o;
  o.pixel_stride = 1;
  const BandScan s = makeBandScan(wallFrame(), {0.1, 0.0, 0.5, 0, 0, 0}, o);
  // Every pixel of a column sees the wall at the same floor point: one hit a column (the 5 mm grid
  // may split a column's point in two where the point lies on a grid line).
  ASSERT_GT(s.hitCount(), 0u);
  EXPECT_LE(s.hitCount(), 2u * 64u);
  std::set<std::pair<int, int>> unique;
  for (std::size_t i = 0; i < s.hitCount(); ++i) {
    EXPECT_NEAR(s.hits[2 * i] * BandScan::kHitQuantum, 2.0, BandScan::kHitQuantum);  // relative to the camera
    unique.insert({s.hits[2 * i], s.hits[2 * i + 1]});
  }
  EXPECT_EQ(unique.size(), s.hitCount());
  ASSERT_FALSE(s.nearest_hit.empty());
  for (std::size_t b = 0; b < s.nearest_hit.size(); ++b) {
    const double bearing = -s.half_span + (double(b) + 0.5) * s.bin_width;
    // The nearest hit of a bin lies within the bin: at least 2 m, at most 2 m over the bin's far edge's cosine.
    EXPECT_GE(s.nearest_hit[b], 2.0 - 1e-6) << b;
    EXPECT_LE(s.nearest_hit[b], 2.0 / std::cos(std::abs(bearing) + s.bin_width) + 1e-6) << b;
  }
  EXPECT_DOUBLE_EQ(s.camera_x, 0.1);
  EXPECT_GT(s.bytes(), s.hits.size() * sizeof(std::int16_t));
}

TEST(BandScan, FusedAtTheCarsPoseMarksTheWallWhereTheFrameDoes) {
  GridBuilderOptions o;
  const MapExtent extent{-4, 4, -4, 4};
  const render::RgbdFrame f = wallFrame();
  const Pose2 car{0.5, -1.0, 0.7};
  GridBuilder fromFrame(extent, o), fromScan(extent, o);
  render::Pose3 camera = f.sensor_on_car;
  camera.x = car.x + std::cos(car.theta) * 0.1, camera.y = car.y + std::sin(car.theta) * 0.1, camera.yaw = car.theta;
  fromFrame.insert(f, camera);
  fromScan.insert(makeBandScan(f, f.sensor_on_car, o), car);
  const OccupancyGrid a = fromFrame.grid(), b = fromScan.grid();
  // The hits' 5 mm grid moves a hit by at most 3.6 mm: across a cell's edge at most, never farther.
  const auto occupiedNear = [](const OccupancyGrid& g, int cx, int cy) {
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (g.inside(cx + dx, cy + dy) && g.state(cx + dx, cy + dy) == CellState::Occupied) return true;
    return false;
  };
  std::size_t occupied = 0;
  for (int cy = 0; cy < a.height; ++cy)
    for (int cx = 0; cx < a.width; ++cx) {
      if (a.state(cx, cy) == CellState::Occupied) {
        ++occupied;
        EXPECT_TRUE(occupiedNear(b, cx, cy)) << cx << " " << cy;
      }
      if (b.state(cx, cy) == CellState::Occupied) {
        EXPECT_TRUE(occupiedNear(a, cx, cy)) << cx << " " << cy;
      }
      // Free space is the same rays from the same camera pose.
      EXPECT_EQ(a.state(cx, cy) == CellState::Free, b.state(cx, cy) == CellState::Free) << cx << " " << cy;
    }
  EXPECT_GT(occupied, 10u);
}

// One bin along +x from the camera at the base: a hit at `hit` m (or none, the floor seen to
// `seen` m), the view spanning the height band from `fullBand` m on.
BandScan rayScan(const GridBuilderOptions& o, double hit, double seen, double fullBand) {
  BandScan s;
  s.half_span = 0.01, s.bin_width = 0.02, s.full_band_distance = fullBand;
  s.z_min = o.z_min, s.z_max = o.z_max, s.range_max = o.range_max;
  if (std::isfinite(hit)) s.hits = {std::int16_t(std::lround(hit / BandScan::kHitQuantum)), 0};
  s.nearest_hit = {float(hit)};
  s.farthest_seen = {float(seen)};
  return s;
}

// A table's apron seen from 2 m is an obstacle; from 0.5 m the camera sees under it (only the lower
// part of the band): the online grid, which frees cells nearer than the full band, must not free it.
TEST(GridBuilder, APartialViewUnderAnApronDoesNotFreeWhatAFullerViewSawOccupied) {
  GridBuilderOptions o;
  o.free_needs_full_band = false;
  const MapExtent extent{-4, 4, -4, 4};
  const Vec2 apron{2.01, 0.0}, floorBefore{1.71, 0.0};
  const auto stateAfter = [&](bool keep, const Vec2& p) {
    GridBuilderOptions k = o;
    k.partial_view_keeps_occupied = keep;
    GridBuilder g(extent, k);
    for (int i = 0; i < 3; ++i) g.insert(rayScan(k, 2.01, 0, 1.0), Pose2{0, 0, 0});  // from 2 m: the apron
    for (int i = 0; i < 30; ++i) g.insert(rayScan(k, INFINITY, 1.0, 1.0), Pose2{1.5, 0, 0});  // from 0.5 m: under it
    const OccupancyGrid grid = g.grid();
    int cx, cy;
    EXPECT_TRUE(grid.cellOf(p, cx, cy));
    return grid.state(cx, cy);
  };
  EXPECT_EQ(stateAfter(false, apron), CellState::Free);  // what the online grid did
  EXPECT_EQ(stateAfter(true, apron), CellState::Occupied);
  // Unknown floor the partial view passes is freed either way: the car may drive there next.
  EXPECT_EQ(stateAfter(true, floorBefore), CellState::Free);
}

TEST(BandScan, BadInputIsRefused) {
  GridBuilderOptions o;
  render::RgbdFrame f = wallFrame();
  const BandScan s = makeBandScan(f, f.sensor_on_car, o);
  GridBuilderOptions other = o;
  other.z_max = 0.8;
  GridBuilder grid({-4, 4, -4, 4}, other);
  EXPECT_THROW(grid.insert(s, Pose2{}), std::invalid_argument);
  f.depth_mm.pop_back();
  EXPECT_THROW(makeBandScan(f, f.sensor_on_car, o), std::invalid_argument);
}

// A mapping drive keeps a frame's scan only when the car moved or turned enough since the last kept
// one, so a car standing still adds nothing; both thresholds 0 keep every frame.
TEST(ScanKeeping, AFrameIsKeptOnlyWhenTheCarMovedOrTurnedEnough) {
  const ScanKeepingOptions o;  // 3 cm, 3 degrees
  const Pose2 last{1.0, 2.0, 0.5};
  EXPECT_FALSE(o.keeps(last, last));
  EXPECT_FALSE(o.keeps(last, {1.02, 2.0, 0.5 + 0.04}));
  EXPECT_TRUE(o.keeps(last, {1.0, 2.031, 0.5}));
  EXPECT_TRUE(o.keeps(last, {1.0, 2.0, 0.5 - 0.06}));
  // Turning through +-pi is a small turn, not a full one.
  EXPECT_FALSE(o.keeps({0, 0, M_PI - 0.01}, {0, 0, -M_PI + 0.01}));
  ScanKeepingOptions every;
  every.min_distance = every.min_angle = 0;
  EXPECT_TRUE(every.keeps(last, last));
}

}  // namespace
}  // namespace lightnav::mapping
