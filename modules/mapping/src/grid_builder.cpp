// Fusing depth frames into the occupancy grid (grid_builder.h describes the per-frame model).
#include "lightnav/mapping/grid_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include "lightnav/render/camera_model.h"
#include "mrpt_grid.h"

namespace lightnav::mapping {

namespace {

constexpr std::uint8_t kUntouched = 0, kFreeMark = 1, kHitMark = 2;

}  // namespace

struct GridBuilder::Impl {
  GridBuilderOptions options;
  OccupancyGrid cells;  // the geometry (its occupancy is not kept up to date: `map` holds the evidence)
  mrpt::maps::COccupancyGridMap2D map;
  std::vector<std::uint8_t> mark;     // this frame's update of each cell
  std::vector<std::uint32_t> touched;  // cells marked this frame
  std::vector<double> nearestHit, farthestSeen;  // per bearing bin (m)
  std::uint64_t frames = 0;

  // The bins' nearest hits as one horizontal range scan at the camera, traced by MRPT.
  void insertScan(const render::Pose3& pose, double halfSpan) {
    mrpt::obs::CObservation2DRangeScan scan;
    const std::size_t n = nearestHit.size();
    scan.resizeScan(n);
    scan.aperture = float(2 * halfSpan * (n - 1) / n);  // between the first and the last bin's centre
    scan.rightToLeft = true;
    scan.maxRange = float(options.range_max);
    scan.sensorPose = mrpt::poses::CPose3D(pose.x, pose.y, 0, pose.yaw, 0, 0);
    for (std::size_t b = 0; b < n; ++b) {
      const bool hit = std::isfinite(nearestHit[b]);
      scan.setScanRange(b, hit ? float(nearestHit[b]) : 0.f);
      scan.setScanRangeValidity(b, hit);
    }
    map.insertionOptions.maxDistanceInsertion = float(options.range_max);
    map.insertionOptions.maxOccupancyUpdateCertainty = float(options.hit_probability);
    map.insertionOptions.maxFreenessUpdateCertainty = float(1.0 - options.miss_probability);
    map.insertObservation(scan);
  }

  void markCell(const Vec2& p, std::uint8_t m) {
    int cx, cy;
    if (!cells.cellOf(p, cx, cy)) return;
    const std::size_t i = cells.index(cx, cy);
    if (mark[i] >= m) return;
    if (mark[i] == kUntouched) touched.push_back(std::uint32_t(i));
    mark[i] = m;
  }
};

GridBuilder::GridBuilder(const MapExtent& extent, const GridBuilderOptions& options) : impl_(new Impl) {
  impl_->options = options;
  impl_->cells = OccupancyGrid::covering(extent, options.resolution);
  impl_->cells.occupied_thresh = options.occupied_thresh;
  impl_->cells.free_thresh = options.free_thresh;
  copyToMrpt(impl_->cells, impl_->map);
  impl_->cells.occupancy = {};
  impl_->mark.assign(impl_->cells.cellCount(), kUntouched);
}

GridBuilder::~GridBuilder() = default;
GridBuilder::GridBuilder(GridBuilder&&) noexcept = default;
GridBuilder& GridBuilder::operator=(GridBuilder&&) noexcept = default;

std::uint64_t GridBuilder::framesInserted() const { return impl_->frames; }
const GridBuilderOptions& GridBuilder::options() const { return impl_->options; }

void GridBuilder::insert(const render::RgbdFrame& frame, const render::Pose3& pose) {
  Impl& m = *impl_;
  const GridBuilderOptions& o = m.options;
  const render::PinholeIntrinsics& k = frame.intrinsics;
  const std::array<double, 9> R = render::bodyRotation(pose);
  const int stride = o.pixel_stride;
  if (frame.depth_mm.size() != std::size_t(k.width) * std::size_t(k.height) || !(k.fx > 0) || !(k.fy > 0))
    throw std::invalid_argument("GridBuilder::insert: the frame's depth image does not match its intrinsics");

  // Bearing bins relative to the camera's heading, `stride` pixels wide at the image centre.
  double halfSpan = std::atan(std::max(k.cx, k.width - 1 - k.cx) / k.fx) + 1e-6;
  const double binWidth = stride / k.fx;
  const int bins = int(std::ceil(2 * halfSpan / binWidth));
  halfSpan = 0.5 * bins * binWidth;  // bins centred on the heading, as a range scan's rays
  m.nearestHit.assign(std::size_t(bins), std::numeric_limits<double>::infinity());
  m.farthestSeen.assign(std::size_t(bins), 0.0);
  const double headingX = std::cos(pose.yaw), headingY = std::sin(pose.yaw);
  const double rangeMax2 = o.range_max * o.range_max;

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
      const int b = int((bearing + halfSpan) / binWidth);
      if (b < 0 || b >= bins) continue;
      if (dist2 > rangeMax2) {
        m.farthestSeen[std::size_t(b)] = o.range_max;
        continue;
      }
      const double dist = std::sqrt(dist2);
      if (h >= o.z_min && h <= o.z_max) {
        m.markCell({pose.x + dx, pose.y + dy}, kHitMark);
        m.nearestHit[std::size_t(b)] = std::min(m.nearestHit[std::size_t(b)], dist);
      } else {
        m.farthestSeen[std::size_t(b)] = std::max(m.farthestSeen[std::size_t(b)], dist);
      }
    }
  }

  if (o.ray_casting == GridBuilderOptions::RayCasting::MrptScan) {
    for (const std::uint32_t i : m.touched) m.mark[i] = kUntouched;  // MRPT inserts the scan's ends itself
    m.touched.clear();
    m.insertScan(pose, halfSpan);
    ++m.frames;
    return;
  }

  // Free space along each bin's centre bearing, up to a cell short of its nearest hit (or to the
  // farthest point it saw), from where the view spans the whole band.
  const double start = o.free_needs_full_band ? render::fullBandDistance(k, pose, o.z_min, o.z_max) : 0.0;
  const double step = 0.5 * o.resolution;
  for (int b = 0; b < bins; ++b) {
    const bool hit = std::isfinite(m.nearestHit[std::size_t(b)]);
    const double end = hit ? m.nearestHit[std::size_t(b)] - o.resolution : m.farthestSeen[std::size_t(b)];
    if (!(end > start)) continue;
    const double a = pose.yaw - halfSpan + (b + 0.5) * binWidth;
    const double ux = std::cos(a), uy = std::sin(a);
    for (double d = start; d <= end; d += step) m.markCell({pose.x + d * ux, pose.y + d * uy}, kFreeMark);
  }

  // One Bayesian update per touched cell (MRPT's cells hold free-ness: 1 - P(occupied)).
  const float hitFreeness = float(1.0 - o.hit_probability), missFreeness = float(1.0 - o.miss_probability);
  const int w = m.cells.width;
  for (const std::uint32_t i : m.touched) {
    m.map.updateCell(int(i % std::uint32_t(w)), int(i / std::uint32_t(w)), m.mark[i] == kHitMark ? hitFreeness : missFreeness);
    m.mark[i] = kUntouched;
  }
  m.touched.clear();
  ++m.frames;
}

OccupancyGrid GridBuilder::grid() const {
  OccupancyGrid g = copyFromMrpt(impl_->map, impl_->options.occupied_thresh, impl_->options.free_thresh);
  fillEnclosedHoles(g, impl_->options.fill_holes_max_area);
  return g;
}

render::RgbdFrame subsampleDepth(const render::RgbdFrame& frame, int s) {
  const render::PinholeIntrinsics& k = frame.intrinsics;
  if (s < 1) throw std::invalid_argument("subsampleDepth: the stride must be >= 1");
  if (frame.depth_mm.size() != std::size_t(k.width) * std::size_t(k.height))
    throw std::invalid_argument("subsampleDepth: the frame's depth image does not match its intrinsics");
  render::RgbdFrame out;
  out.timestamp = frame.timestamp;
  out.index = frame.index;
  out.car_pose = frame.car_pose;
  out.sensor_on_car = frame.sensor_on_car;
  out.sensor_in_world = frame.sensor_in_world;
  out.intrinsics = k;
  out.intrinsics.width = (k.width + s - 1) / s;
  out.intrinsics.height = (k.height + s - 1) / s;
  out.intrinsics.fx = k.fx / s, out.intrinsics.fy = k.fy / s;
  out.intrinsics.cx = k.cx / s, out.intrinsics.cy = k.cy / s;
  out.depth_mm.reserve(std::size_t(out.intrinsics.width) * std::size_t(out.intrinsics.height));
  for (int r = 0; r < k.height; r += s)
    for (int c = 0; c < k.width; c += s) out.depth_mm.push_back(frame.depth_mm[std::size_t(r) * std::size_t(k.width) + std::size_t(c)]);
  return out;
}

}  // namespace lightnav::mapping
