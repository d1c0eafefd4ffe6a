#pragma once
// One depth frame reduced to what GridBuilder fuses (grid_builder.h's per-frame model): its
// obstacle hits in the height band as floor points, and per bearing bin the nearest hit and the
// farthest point seen, all in a planar base frame the camera is fixed to (the car). Made once from
// the frame, it can be fused at any pose of that base: the mapping drive keeps one per tracked
// frame and fuses them again at the poses the finished map gives (docs/mapping.md "Memory").
#include <cmath>
#include <cstdint>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/render/rgbd_frame.h"

namespace lightnav {
class ConfigSection;
}

namespace lightnav::mapping {

struct GridBuilderOptions;

// Which tracked frames a mapping drive keeps a scan of for its final grid (docs/mapping.md
// "Memory"): a frame whose car moved less than min_distance and turned less than min_angle since
// the last kept one sees nearly what that one saw, and its evidence would only count twice. The
// drive's memory then grows with the ground it covers, not with the time it takes (a car standing
// still keeps nothing). Both 0: every frame.
struct ScanKeepingOptions {
  double min_distance = 0.03;  // (m)
  double min_angle = 0.0524;   // (rad; [mapping] keep_scan_angle_deg, 3 deg)
  bool keeps(const Pose2& lastKept, const Pose2& now) const {
    return (now.position() - lastKept.position()).norm() >= min_distance ||
           std::abs(wrapToPi(now.theta - lastKept.theta)) >= min_angle;
  }
  // Reads keep_scan_distance and keep_scan_angle_deg (no check for unknown keys: MappingOptions does that).
  static ScanKeepingOptions readFrom(ConfigSection& section);
};

struct BandScan {
  static constexpr double kHitQuantum = 0.005;  // (m) the hits' grid: a quarter of a 2 cm cell

  // The camera in the base frame, on the floor plane.
  double camera_x = 0, camera_y = 0;  // (m)
  double camera_yaw = 0;              // (rad) its heading; the bins' bearings are relative to it
  double half_span = 0;  // (rad) the bins cover [-half_span, half_span] about the heading
  double bin_width = 0;  // (rad)
  double full_band_distance = 0;  // (m) from this distance on the view spans [z_min, z_max]
  // The options it was made with (m); a grid with others refuses it.
  double z_min = 0, z_max = 0, range_max = 0;
  // The hits relative to the camera's position, in the base frame's axes, in kHitQuantum units:
  // x0, y0, x1, y1, ...; each point of that grid once.
  std::vector<std::int16_t> hits;
  std::vector<float> nearest_hit;    // (m) per bin; +infinity: no hit
  std::vector<float> farthest_seen;  // (m) per bin: the farthest point seen outside the band
                                     // (range_max when a point lay beyond it), 0: none

  std::size_t hitCount() const { return hits.size() / 2; }
  std::size_t bytes() const;  // the memory it holds (bytes)
};

// The scan of `frame` with its camera at `cameraInBase` (MRPT convention; its yaw, pitch, roll, z
// are the camera's on the base, x and y its place on it), reading every options.pixel_stride-th
// pixel. Throws std::invalid_argument if the depth image does not match the frame's intrinsics.
BandScan makeBandScan(const render::RgbdFrame& frame, const render::Pose3& cameraInBase, const GridBuilderOptions& options);

}  // namespace lightnav::mapping
