#include "lightnav/nav/local_obstacle_layer.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

#include "lightnav/mapping/circle_cover.h"
#include "lightnav/mapping/grid_builder.h"
#include "lightnav/mapping/obstacle_extraction.h"
#include "sparse_group_cover.h"

namespace lightnav::nav {
namespace {

mapping::GridBuilderOptions gridOptions(const LocalObstacleLayerOptions& o) {
  mapping::GridBuilderOptions g;
  g.resolution = o.resolution;
  g.z_min = o.z_min;
  g.z_max = o.z_max;
  g.range_max = o.range;
  g.pixel_stride = o.pixel_stride;
  g.fill_holes_max_area = 0;  // a box seen from one side is a line of cells; nothing to fill
  return g;
}

// Cells that belong to a mapped obstacle (its rectangle grown by `margin`): never "new".
std::vector<bool> knownCells(const mapping::OccupancyGrid& grid, const std::vector<planning::MapObstacle>& known,
                             double margin) {
  std::vector<bool> mask(grid.cellCount(), false);
  for (int cy = 0; cy < grid.height; ++cy)
    for (int cx = 0; cx < grid.width; ++cx) {
      const Vec2 c = grid.cellCenter(cx, cy);
      for (const planning::MapObstacle& o : known)
        if (pointRectDistance(c, o.rect) <= margin) {
          mask[grid.index(cx, cy)] = true;
          break;
        }
    }
  return mask;
}

// A group of occupied cells as the band and the re-planner see it: its rectangle and that
// rectangle's discs when the cells fill it, else discs and rectangles over its cells.
struct Group {
  Vec2 centre;                      // its rectangle's centre: what the velocity estimate follows
  std::vector<OrientedRect> parts;
  std::vector<Circle> circles;
};

// Cells filling less than this share of their group's rectangle are covered block by block.
constexpr double kSolidFill = 0.5;
constexpr double kBlock = 0.2;  // block side for sparse groups (m)

}  // namespace

struct LocalObstacleLayer::Impl {
  LocalObstacleLayerOptions options;
  mapping::MapExtent room;
  mapping::GridBuilder older, younger;  // `older` started memory/2 before `younger`
  double older_start = 0, younger_start = 0;
  bool started = false;
  std::vector<bool> known;
  mapping::ObstacleExtractionOptions extraction;
  std::size_t frames = 0, frames_at_query = 0;
  double latest_t = 0;
  std::deque<std::pair<double, std::vector<Vec2>>> history;  // group centres of earlier queries
  std::vector<local::LocalObstacle> obstacles;
  std::vector<OrientedRect> rectangles;

  Impl(const mapping::MapExtent& r, const std::vector<planning::MapObstacle>& k, const LocalObstacleLayerOptions& o)
      : options(o), room(r), older(r, gridOptions(o)), younger(r, gridOptions(o)) {
    known = knownCells(older.grid(), k, o.known_margin);
    extraction.merge_distance = 2 * o.resolution;
    extraction.min_obstacle_area = o.min_area;
    extraction.wall_margin = o.wall_margin;
  }

  std::vector<Group> groups() const {
    mapping::OccupancyGrid grid = older.grid();
    for (std::size_t i = 0; i < grid.cellCount(); ++i)
      if (known[i]) grid.occupancy[i] = 0.0f;
    const mapping::CircleCoverOptions cover{mapping::CircleCover::Multiple, 8};
    std::vector<Group> out;
    const double cellArea = grid.resolution * grid.resolution;
    for (const mapping::ExtractedObstacle& e : mapping::extractObstacles(grid, extraction, room)) {
      const double fill = e.cells * cellArea / std::max(e.rect.length * e.rect.width, cellArea);
      if (fill >= kSolidFill) {
        out.push_back({e.rect.center, {e.rect}, mapping::coverCircles(e.rect, cover)});
      } else {
        CellBlockCover blocks = coverOccupiedCells(grid, e.rect, kBlock, room, extraction.wall_margin);
        out.push_back({e.rect.center, std::move(blocks.parts), std::move(blocks.circles)});
      }
    }
    return out;
  }

  // Velocity of a group at `c` now, against the centres seen about one window earlier.
  Vec2 velocityOf(const Vec2& c, double t) const {
    if (!options.estimate_velocity) return {};
    const std::pair<double, std::vector<Vec2>>* past = nullptr;
    for (const auto& h : history)
      if (t - h.first >= options.velocity_window) past = &h;  // the newest one at least a window old
    if (!past || t - past->first <= 0) return {};
    double best = options.association_distance;
    const Vec2* match = nullptr;
    for (const Vec2& p : past->second)
      if ((p - c).norm() < best) best = (p - c).norm(), match = &p;
    if (!match) return {};
    Vec2 v = (c - *match) * (1.0 / (t - past->first));
    const double speed = v.norm();
    if (speed < options.min_speed) return {};
    if (speed > options.max_speed) v = v * (options.max_speed / speed);
    return v;
  }

  void update() {
    const double t = latest_t;
    const std::vector<Group> found = groups();
    obstacles.clear();
    rectangles.clear();
    std::vector<Vec2> centres;
    for (const Group& g : found) {
      const Vec2 v = velocityOf(g.centre, t);
      for (const Circle& c : g.circles) obstacles.push_back({c.center, c.radius, v});
      rectangles.insert(rectangles.end(), g.parts.begin(), g.parts.end());
      centres.push_back(g.centre);
    }
    history.emplace_back(t, std::move(centres));
    while (history.size() > 2 && t - history[1].first >= options.velocity_window) history.pop_front();
  }
};

LocalObstacleLayer::LocalObstacleLayer(const mapping::MapExtent& room, std::vector<planning::MapObstacle> known,
                                       const LocalObstacleLayerOptions& options)
    : impl_(std::make_unique<Impl>(room, known, options)) {}
LocalObstacleLayer::~LocalObstacleLayer() = default;
LocalObstacleLayer::LocalObstacleLayer(LocalObstacleLayer&&) noexcept = default;
LocalObstacleLayer& LocalObstacleLayer::operator=(LocalObstacleLayer&&) noexcept = default;

void LocalObstacleLayer::addFrame(const render::RgbdFrame& frame, const render::Pose3& cameraInWorld) {
  Impl& im = *impl_;
  const double t = frame.timestamp;
  if (!im.started) {
    im.older_start = t;
    im.younger_start = t + im.options.memory / 2;  // takes frames from then on
    im.started = true;
  }
  if (t - im.older_start >= im.options.memory) {  // the older grid forgets: the younger takes over
    std::swap(im.older, im.younger);
    im.older_start = im.younger_start;
    im.younger = mapping::GridBuilder(im.room, gridOptions(im.options));
    im.younger_start = t;
  }
  // One scan of the frame for both grids (the world as its base).
  const mapping::BandScan scan = mapping::makeBandScan(frame, cameraInWorld, im.older.options());
  im.older.insert(scan, Pose2{});
  if (t >= im.younger_start) im.younger.insert(scan, Pose2{});
  impl_->latest_t = frame.timestamp;
  ++impl_->frames;
}

const std::vector<local::LocalObstacle>& LocalObstacleLayer::obstacles() {
  if (impl_->frames != impl_->frames_at_query) {
    impl_->update();
    impl_->frames_at_query = impl_->frames;
  }
  return impl_->obstacles;
}

const std::vector<OrientedRect>& LocalObstacleLayer::rectangles() {
  obstacles();
  return impl_->rectangles;
}

std::size_t LocalObstacleLayer::framesAdded() const { return impl_->frames; }

}  // namespace lightnav::nav
