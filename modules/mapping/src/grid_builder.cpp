// Fusing depth frames into the occupancy grid (grid_builder.h describes the per-frame model).
#include "lightnav/mapping/grid_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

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
  std::uint64_t frames = 0;

  // The bins' nearest hits as one horizontal range scan at the camera, traced by MRPT.
  void insertScan(const BandScan& band, double camX, double camY, double camYaw) {
    mrpt::obs::CObservation2DRangeScan scan;
    const std::size_t n = band.nearest_hit.size();
    scan.resizeScan(n);
    scan.aperture = float(2 * band.half_span * (n - 1) / n);  // between the first and the last bin's centre
    scan.rightToLeft = true;
    scan.maxRange = float(options.range_max);
    scan.sensorPose = mrpt::poses::CPose3D(camX, camY, 0, camYaw, 0, 0);
    for (std::size_t b = 0; b < n; ++b) {
      const bool hit = std::isfinite(band.nearest_hit[b]);
      scan.setScanRange(b, hit ? band.nearest_hit[b] : 0.f);
      scan.setScanRangeValidity(b, hit);
    }
    map.insertionOptions.maxDistanceInsertion = float(options.range_max);
    map.insertionOptions.maxOccupancyUpdateCertainty = float(options.hit_probability);
    map.insertionOptions.maxFreenessUpdateCertainty = float(1.0 - options.miss_probability);
    map.insertObservation(scan);
  }

  // Marks the cell at p for this frame's update; a free mark skips a cell more likely occupied
  // than free when keepOccupied (MRPT's cells hold free-ness).
  void markCell(const Vec2& p, std::uint8_t m, bool keepOccupied = false) {
    int cx, cy;
    if (!cells.cellOf(p, cx, cy)) return;
    if (keepOccupied && map.getCell(cx, cy) < 0.5f) return;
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

void GridBuilder::insert(const render::RgbdFrame& frame, const render::Pose3& cameraInWorld) {
  insert(makeBandScan(frame, cameraInWorld, impl_->options), Pose2{});
}

void GridBuilder::insert(const BandScan& scan, const Pose2& base) {
  Impl& m = *impl_;
  const GridBuilderOptions& o = m.options;
  if (scan.z_min != o.z_min || scan.z_max != o.z_max || scan.range_max != o.range_max)
    throw std::invalid_argument("GridBuilder::insert: the scan was made with another height band or range_max");
  // The camera in the world, on the floor plane.
  const double c = std::cos(base.theta), sn = std::sin(base.theta);
  const double camX = base.x + c * scan.camera_x - sn * scan.camera_y, camY = base.y + sn * scan.camera_x + c * scan.camera_y;
  const double camYaw = base.theta + scan.camera_yaw;

  for (std::size_t i = 0; i + 1 < scan.hits.size(); i += 2) {
    const double hx = scan.hits[i] * BandScan::kHitQuantum, hy = scan.hits[i + 1] * BandScan::kHitQuantum;
    m.markCell({camX + c * hx - sn * hy, camY + sn * hx + c * hy}, kHitMark);
  }
  const int bins = int(scan.nearest_hit.size());

  if (o.ray_casting == GridBuilderOptions::RayCasting::MrptScan) {
    for (const std::uint32_t i : m.touched) m.mark[i] = kUntouched;  // MRPT inserts the scan's ends itself
    m.touched.clear();
    m.insertScan(scan, camX, camY, camYaw);
    ++m.frames;
    return;
  }

  // Free space along each bin's centre bearing, up to a cell short of its nearest hit (or to the
  // farthest point it saw), from where the view spans the whole band.
  const double start = o.free_needs_full_band ? scan.full_band_distance : 0.0;
  const double keepOccupiedUntil = o.partial_view_keeps_occupied ? scan.full_band_distance : 0.0;
  const double step = 0.5 * o.resolution;
  for (int b = 0; b < bins; ++b) {
    const bool hit = std::isfinite(scan.nearest_hit[std::size_t(b)]);
    const double end = hit ? scan.nearest_hit[std::size_t(b)] - o.resolution : scan.farthest_seen[std::size_t(b)];
    if (!(end > start)) continue;
    const double a = camYaw - scan.half_span + (b + 0.5) * scan.bin_width;
    const double ux = std::cos(a), uy = std::sin(a);
    for (double d = start; d <= end; d += step) m.markCell({camX + d * ux, camY + d * uy}, kFreeMark, d < keepOccupiedUntil);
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

}  // namespace lightnav::mapping
