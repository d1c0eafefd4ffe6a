// A depth frame's band scan (band_scan.h): the per-pixel half of GridBuilder's per-frame model.
#include "lightnav/mapping/band_scan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "lightnav/mapping/grid_builder.h"
#include "lightnav/render/camera_model.h"

namespace lightnav::mapping {

std::size_t BandScan::bytes() const {
  return sizeof(BandScan) + hits.capacity() * sizeof(std::int16_t) +
         (nearest_hit.capacity() + farthest_seen.capacity()) * sizeof(float);
}

BandScan makeBandScan(const render::RgbdFrame& frame, const render::Pose3& pose, const GridBuilderOptions& o) {
  const render::PinholeIntrinsics& k = frame.intrinsics;
  if (frame.depth_mm.size() != std::size_t(k.width) * std::size_t(k.height) || !(k.fx > 0) || !(k.fy > 0))
    throw std::invalid_argument("makeBandScan: the frame's depth image does not match its intrinsics");
  const std::array<double, 9> R = render::bodyRotation(pose);
  const int stride = o.pixel_stride;
  BandScan s;
  s.camera_x = pose.x, s.camera_y = pose.y, s.camera_yaw = pose.yaw;
  s.z_min = o.z_min, s.z_max = o.z_max, s.range_max = o.range_max;
  s.full_band_distance = render::fullBandDistance(k, pose, o.z_min, o.z_max);

  // Bearing bins relative to the camera's heading, `stride` pixels wide at the image centre.
  double halfSpan = std::atan(std::max(k.cx, k.width - 1 - k.cx) / k.fx) + 1e-6;
  const double binWidth = stride / k.fx;
  const int bins = int(std::ceil(2 * halfSpan / binWidth));
  s.half_span = 0.5 * bins * binWidth;  // bins centred on the heading, as a range scan's rays
  s.bin_width = binWidth;
  s.nearest_hit.assign(std::size_t(bins), std::numeric_limits<float>::infinity());
  s.farthest_seen.assign(std::size_t(bins), 0.f);
  const double headingX = std::cos(pose.yaw), headingY = std::sin(pose.yaw);
  const double rangeMax2 = o.range_max * o.range_max;
  const double perQuantum = 1.0 / BandScan::kHitQuantum;

  std::vector<std::uint32_t> hits;  // (x, y) in quanta, packed: sorted and made unique below
  for (int r = 0; r < k.height; r += stride) {
    const double yo = -(r - k.cy) / k.fy;
    for (int c = 0; c < k.width; c += stride) {
      const std::uint16_t mm = frame.depth_mm[std::size_t(r) * std::size_t(k.width) + std::size_t(c)];
      if (mm == 0) continue;
      const double z = mm * 0.001, xo = -(c - k.cx) / k.fx;
      const double dx = z * (R[0] + R[1] * xo + R[2] * yo), dy = z * (R[3] + R[4] * xo + R[5] * yo);
      const double h = pose.z + z * (R[6] + R[7] * xo + R[8] * yo);
      const double dist2 = dx * dx + dy * dy;
      const double bearing = std::atan2(headingX * dy - headingY * dx, headingX * dx + headingY * dy);
      const int b = int((bearing + s.half_span) / binWidth);
      if (b < 0 || b >= bins) continue;
      float& farthest = s.farthest_seen[std::size_t(b)];
      if (dist2 > rangeMax2) {
        farthest = float(o.range_max);
        continue;
      }
      const double dist = std::sqrt(dist2);
      if (h >= o.z_min && h <= o.z_max) {
        const auto qx = std::uint16_t(std::int16_t(std::lround(dx * perQuantum)));
        const auto qy = std::uint16_t(std::int16_t(std::lround(dy * perQuantum)));
        hits.push_back(std::uint32_t(qx) << 16 | qy);
        s.nearest_hit[std::size_t(b)] = std::min(s.nearest_hit[std::size_t(b)], float(dist));
      } else {
        farthest = std::max(farthest, float(dist));
      }
    }
  }
  std::sort(hits.begin(), hits.end());
  hits.erase(std::unique(hits.begin(), hits.end()), hits.end());
  s.hits.reserve(2 * hits.size());
  for (const std::uint32_t h : hits) s.hits.push_back(std::int16_t(h >> 16)), s.hits.push_back(std::int16_t(h & 0xFFFF));
  return s;
}

}  // namespace lightnav::mapping
