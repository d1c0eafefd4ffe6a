#include "lightnav/studies/exploration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "lightnav/mapping/costmap.h"
#include "lightnav/mapping/costmap_paths.h"
#include "lightnav/mapping/frontiers.h"

namespace lightnav::studies {
namespace {

constexpr double kBucket = 0.2;  // (m) frontier cells are counted in buckets of this side
constexpr int kBins = 72;        // heading histogram of a view pose (5 degrees a bin)

// A frontier bucket: where its cells are and how much frontier (m) they make.
struct FrontierSample {
  Vec2 position;
  double length = 0;
  std::size_t bucket = 0;
};

}  // namespace

ExplorationOptions ExplorationOptions::readFrom(ConfigSection& sec) {
  ExplorationOptions o;
  o.time_budget = sec.number("explore_time", o.time_budget, NumberRule::positiveValue());
  o.grid_resolution = sec.number("explore_resolution", o.grid_resolution, NumberRule::between(0.01, 0.5));
  o.area_margin = sec.number("explore_area_margin", o.area_margin, NumberRule::between(0, 5));
  o.min_frontier_cells = int(sec.integer("explore_min_frontier_cells", o.min_frontier_cells, 1, 10000));
  o.view_min = sec.number("explore_view_min", o.view_min, NumberRule::between(0, 20));
  o.view_max = sec.number("explore_view_max", o.view_max, NumberRule::between(0.1, 20));
  if (o.view_max <= o.view_min) sec.fail("explore_view_max", "must be greater than explore_view_min");
  o.view_half_angle_deg = sec.number("explore_view_half_angle_deg", o.view_half_angle_deg, NumberRule::between(1, 180));
  o.candidate_spacing = sec.number("explore_candidate_spacing", o.candidate_spacing, NumberRule::between(0.01, 5));
  o.gain_weight = sec.number("explore_gain_weight", o.gain_weight, NumberRule::atLeast(0));
  o.min_gain = sec.number("explore_min_gain", o.min_gain, NumberRule::atLeast(0));
  o.clearance = sec.number("explore_clearance", o.clearance, NumberRule::between(0, 5));
  o.speed = sec.number("explore_speed", o.speed, NumberRule::positiveValue());
  o.turn_rate = sec.number("explore_turn_rate", o.turn_rate, NumberRule::positiveValue());
  o.look_around_rate = sec.number("explore_look_around_rate", o.look_around_rate, NumberRule::positiveValue());
  o.replan_period = sec.number("explore_replan_period", o.replan_period, NumberRule::positiveValue());
  o.leg_time = sec.number("explore_leg_time", o.leg_time, NumberRule::positiveValue());
  o.revisit_distance = sec.number("explore_revisit_distance", o.revisit_distance, NumberRule::atLeast(0));
  o.revisit_age = sec.number("explore_revisit_age", o.revisit_age, NumberRule::atLeast(0));
  o.return_home = sec.flag("explore_return_home", o.return_home);
  o.visit_distance = sec.number("explore_visit_distance", o.visit_distance, NumberRule::between(0, 100));
  o.min_visit_area = sec.number("explore_min_visit_area", o.min_visit_area, NumberRule::atLeast(0));
  return o;
}

mapping::GridBuilderOptions ExplorationOptions::onlineGrid(const mapping::GridBuilderOptions& mapGrid) const {
  mapping::GridBuilderOptions g = mapGrid;
  g.resolution = grid_resolution;
  g.free_needs_full_band = false;
  g.partial_view_keeps_occupied = true;
  return g;
}

// What every query plans on: the grid with the car's footprints free, its costmap (occupied cells
// grown by the clearance; unknown cells impassable), the paths from the car, the frontier samples.
struct Explorer::Workspace {
  mapping::OccupancyGrid grid;
  std::optional<mapping::CostmapPaths> paths;
  std::vector<FrontierSample> samples;

  // True when nothing occupied lies on the segment a-b (the view of a frontier from a pose).
  bool lineOfSight(const Vec2& a, const Vec2& b) const {
    const int n = std::max(1, int(std::ceil((b - a).norm() / (grid.resolution / 2))));
    for (int k = 0; k < n; ++k) {  // the end cell itself is the frontier (free)
      int cx = 0, cy = 0;
      if (grid.cellOf(a + (b - a) * (double(k) / n), cx, cy) && grid.state(cx, cy) == mapping::CellState::Occupied)
        return false;
    }
    return true;
  }
};

Explorer::Explorer(const ExplorationOptions& options, const mapping::MapExtent& area, const Pose2& start,
                   double safe_radius)
    : o_(options), area_(area), safe_radius_(safe_radius) {
  markDriven(start.position());
}

std::size_t Explorer::bucketOf(const Vec2& p) const {
  const auto bx = std::size_t(std::max(0.0, std::floor((p.x - area_.min_x) / kBucket)));
  const auto by = std::size_t(std::max(0.0, std::floor((p.y - area_.min_y) / kBucket)));
  return by * 100000 + bx;
}

void Explorer::markDriven(const Vec2& p) {
  if (driven_track_.empty() || (driven_track_.back() - p).norm() >= o_.candidate_spacing) driven_track_.push_back(p);
  const double r = safe_radius_, res = o_.grid_resolution;
  const int n = int(std::ceil(r / res));
  const int cx = int(std::floor(p.x / res)), cy = int(std::floor(p.y / res));
  for (int y = cy - n; y <= cy + n; ++y)
    for (int x = cx - n; x <= cx + n; ++x)
      if ((Vec2{(x + 0.5) * res, (y + 0.5) * res} - p).norm() <= r) driven_.insert({x, y});
}

Explorer::Workspace Explorer::workspace(const mapping::OccupancyGrid& grid, const Pose2* car) const {
  Workspace w;
  w.grid = grid;
  const float freeP = float(0.5 * grid.free_thresh);
  for (const auto& [x, y] : driven_) {
    int cx = 0, cy = 0;
    if (!w.grid.cellOf({(x + 0.5) * o_.grid_resolution, (y + 0.5) * o_.grid_resolution}, cx, cy)) continue;
    if (w.grid.state(cx, cy) == mapping::CellState::Unknown) w.grid.occupancy[w.grid.index(cx, cy)] = freeP;
  }
  mapping::CostmapOptions co;
  co.inscribed_radius = o_.clearance;
  co.inflation_radius = o_.clearance + 0.3;
  if (car) w.paths.emplace(mapping::inflate(w.grid, co), car->position());
  const mapping::MapExtent inner{area_.min_x + o_.area_margin, area_.max_x - o_.area_margin, area_.min_y + o_.area_margin,
                                 area_.max_y - o_.area_margin};
  std::map<std::size_t, std::pair<Vec2, int>> buckets;
  for (const mapping::Frontier& f : mapping::findFrontiers(w.grid, inner, std::size_t(o_.min_frontier_cells)))
    for (std::size_t i : f.cells) {
      const Vec2 c = w.grid.cellCenter(int(i % std::size_t(w.grid.width)), int(i / std::size_t(w.grid.width)));
      const std::size_t b = bucketOf(c);
      if (set_aside_.count(b)) continue;
      auto& [sum, count] = buckets[b];
      sum = sum + c;
      ++count;
    }
  for (const auto& [b, entry] : buckets)
    w.samples.push_back({entry.first * (1.0 / entry.second), entry.second * w.grid.resolution, b});
  return w;
}

namespace {

// The frontier a pose at `p` sees at its best heading: the length, the heading, the buckets.
struct ViewGain {
  double gain = 0, yaw = 0;
  std::vector<std::size_t> seen;
};

template <class LineOfSight>
ViewGain viewGain(const Vec2& p, const std::vector<FrontierSample>& samples, const ExplorationOptions& o,
                  const LineOfSight& lineOfSight) {
  std::vector<double> bins(kBins, 0.0);
  std::vector<std::pair<int, std::size_t>> inView;  // (bin, sample)
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Vec2 d = samples[k].position - p;
    const double r = d.norm();
    if (r < o.view_min || r > o.view_max || !lineOfSight(p, samples[k].position)) continue;
    const int bin = int(std::floor((std::atan2(d.y, d.x) + kPi) / (2 * kPi) * kBins)) % kBins;
    bins[std::size_t(bin)] += samples[k].length;
    inView.push_back({bin, k});
  }
  ViewGain best;
  if (inView.empty()) return best;
  const int half = std::max(0, int(std::floor(o.view_half_angle_deg / (360.0 / kBins))));
  int bestCentre = 0;
  for (int c = 0; c < kBins; ++c) {
    double sum = 0;
    for (int k = -half; k <= half; ++k) sum += bins[std::size_t((c + k + kBins) % kBins)];
    if (sum > best.gain) best.gain = sum, bestCentre = c;
  }
  best.yaw = -kPi + (bestCentre + 0.5) * (2 * kPi / kBins);
  for (const auto& [bin, k] : inView) {
    const int off = std::abs(((bin - bestCentre) % kBins + kBins + kBins / 2) % kBins - kBins / 2);
    if (off <= half) best.seen.push_back(samples[k].bucket);
  }
  return best;
}

}  // namespace

std::optional<ExplorationGoal> Explorer::nextGoal(const mapping::OccupancyGrid& grid, const Pose2& car) const {
  const Workspace w = workspace(grid, &car);
  if (w.samples.empty()) return std::nullopt;
  const mapping::CostmapPaths& paths = *w.paths;
  const auto los = [&](const Vec2& a, const Vec2& b) { return w.lineOfSight(a, b); };
  const int step = std::max(1, int(std::lround(o_.candidate_spacing / grid.resolution)));
  std::optional<ExplorationGoal> best;
  int bestX = -1, bestY = -1;  // its cell
  double bestScore = -std::numeric_limits<double>::infinity();
  const auto consider = [&](int cx, int cy) {
    if (!paths.reachable(cx, cy)) return;
    const Vec2 p = paths.cellCenter(cx, cy);
    ViewGain g = viewGain(p, w.samples, o_, los);
    if (g.gain < o_.min_gain) return;
    const double score = o_.gain_weight * g.gain - paths.cost(cx, cy);
    if (score <= bestScore) return;
    bestScore = score;
    best = ExplorationGoal{{p.x, p.y, g.yaw}, {}, g.gain, paths.cost(cx, cy), std::move(g.seen)};
    bestX = cx, bestY = cy;
  };
  int ccx = 0, ccy = 0;
  if (paths.cellOf(car.position(), ccx, ccy)) consider(ccx, ccy);  // looking around from where it stands
  for (int cy = 0; cy < paths.costmap().height; cy += step)
    for (int cx = 0; cx < paths.costmap().width; cx += step) consider(cx, cy);
  if (!best) return std::nullopt;
  best->path = paths.pathTo(bestX, bestY);
  return best;
}

std::optional<ExplorationGoal> Explorer::refresh(const mapping::OccupancyGrid& grid, const Pose2& car,
                                                 const ExplorationGoal& goal) const {
  const Workspace w = workspace(grid, &car);
  int cx = 0, cy = 0;
  if (!w.paths->cellOf(goal.pose.position(), cx, cy) || !w.paths->reachable(cx, cy)) return std::nullopt;
  ViewGain g = viewGain(goal.pose.position(), w.samples, o_, [&](const Vec2& a, const Vec2& b) { return w.lineOfSight(a, b); });
  if (g.gain < o_.min_gain) return std::nullopt;
  return ExplorationGoal{{goal.pose.x, goal.pose.y, g.yaw}, w.paths->pathTo(cx, cy), g.gain, w.paths->cost(cx, cy),
                         std::move(g.seen)};
}

std::optional<ExplorationGoal> Explorer::cheapestOf(const mapping::OccupancyGrid& grid, const Pose2& car,
                                                    const std::vector<Pose2>& poses, double tolerance,
                                                    const std::vector<double>& credit) const {
  const Workspace w = workspace(grid, &car);
  const mapping::CostmapPaths& paths = *w.paths;
  const int n = int(std::ceil(tolerance / grid.resolution));
  double bestCost = std::numeric_limits<double>::infinity();
  int bx = -1, by = -1;
  double yaw = 0;
  double bestScore = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose2& pose = poses[i];
    // The reachable cell nearest the pose, within the tolerance.
    int pcx = 0, pcy = 0;
    paths.cellOf(pose.position(), pcx, pcy);
    double nearest = std::numeric_limits<double>::infinity();
    int nx = -1, ny = -1;
    for (int y = pcy - n; y <= pcy + n; ++y)
      for (int x = pcx - n; x <= pcx + n; ++x) {
        if (!paths.reachable(x, y)) continue;
        const double d = (paths.cellCenter(x, y) - pose.position()).norm();
        if (d <= tolerance && d < nearest) nearest = d, nx = x, ny = y;
      }
    const double score = nx >= 0 ? paths.cost(nx, ny) - (i < credit.size() ? credit[i] : 0.0) : bestScore;
    if (score < bestScore) bestScore = score, bestCost = paths.cost(nx, ny), bx = nx, by = ny, yaw = pose.theta;
  }
  if (bx < 0) return std::nullopt;
  const Vec2 c = paths.cellCenter(bx, by);
  return ExplorationGoal{{c.x, c.y, yaw}, paths.pathTo(bx, by), 0.0, bestCost, {}};
}

std::optional<ExplorationGoal> Explorer::nextVisit(const mapping::OccupancyGrid& grid, const Pose2& car) const {
  if (o_.visit_distance <= 0) return std::nullopt;
  const Workspace w = workspace(grid, &car);
  const mapping::CostmapPaths& paths = *w.paths;
  const double r = o_.visit_distance;
  const auto farFromAll = [&](const Vec2& p, const std::vector<Vec2>& places) {
    return std::none_of(places.begin(), places.end(), [&](const Vec2& q) { return (p - q).norm() <= r; });
  };
  // The lattice of reachable places, and those of them not yet within reach of the track.
  const int step = std::max(1, int(std::lround(o_.candidate_spacing / grid.resolution)));
  const double cellArea = (step * grid.resolution) * (step * grid.resolution);
  std::vector<std::pair<int, int>> lattice;
  std::vector<Vec2> unvisited;
  for (int cy = 0; cy < paths.costmap().height; cy += step)
    for (int cx = 0; cx < paths.costmap().width; cx += step) {
      if (!paths.reachable(cx, cy)) continue;
      lattice.push_back({cx, cy});
      const Vec2 p = paths.cellCenter(cx, cy);
      if (farFromAll(p, driven_track_) && farFromAll(p, visits_set_aside_)) unvisited.push_back(p);
    }
  // The place that brings the most of them within reach for its path cost (gain_weight m of path
  // per m^2), at least min_visit_area of them.
  int bx = -1, by = -1;
  double bestScore = -std::numeric_limits<double>::infinity();
  for (const auto& [cx, cy] : lattice) {
    const Vec2 p = paths.cellCenter(cx, cy);
    const double area =
        cellArea * double(std::count_if(unvisited.begin(), unvisited.end(), [&](const Vec2& q) { return (q - p).norm() <= r; }));
    if (area < o_.min_visit_area) continue;
    const double score = o_.gain_weight * area - paths.cost(cx, cy);
    if (score > bestScore) bestScore = score, bx = cx, by = cy;
  }
  if (bx < 0) return std::nullopt;
  std::vector<Vec2> path = paths.pathTo(bx, by);
  const Vec2 at = paths.cellCenter(bx, by);
  const Vec2 from = path.size() >= 2 ? path[path.size() - 2] : car.position();
  const double yaw = (at - from).norm() > 1e-9 ? std::atan2(at.y - from.y, at.x - from.x) : car.theta;
  return ExplorationGoal{{at.x, at.y, yaw}, std::move(path), 0.0, paths.cost(bx, by), {}};
}

void Explorer::setAside(const mapping::OccupancyGrid& grid, const ExplorationGoal& goal) {
  std::set<std::size_t> present;
  for (const FrontierSample& f : workspace(grid, nullptr).samples) present.insert(f.bucket);
  for (std::size_t b : goal.seen)
    if (present.count(b)) set_aside_.insert(b);
}

double Explorer::frontierLength(const mapping::OccupancyGrid& grid) const {
  double n = 0;
  for (const FrontierSample& s : workspace(grid, nullptr).samples) n += s.length;
  return n;
}

}  // namespace lightnav::studies
