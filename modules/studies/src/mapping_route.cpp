#include "lightnav/studies/mapping_route.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "lightnav/common/text.h"

namespace lightnav::studies {
namespace {

// Inside an obstacle's footprint grown by `margin`, or closer than `margin` to a wall.
bool blocked(const world::Scenario& s, const Vec2& p, double margin) {
  const double hx = s.room.size_x / 2, hy = s.room.size_y / 2;
  if (std::abs(p.x) > hx - margin || std::abs(p.y) > hy - margin) return true;
  for (const world::Obstacle& o : s.obstacles)
    if (pointRectDistance(p, o.footprintAt(0)) < margin) return true;
  return false;
}

// Offsets of the lanes: spacing apart, symmetric about 0, within +-half.
std::vector<double> laneOffsets(double half, double spacing) {
  std::vector<double> out;
  for (double o = spacing / 2; o < half; o += spacing) {
    out.push_back(-o);
    out.push_back(o);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The default route's loop along the walls: the rectangle |x| = hx, |y| = hy, counter-clockwise from
// the corner nearest `start`, by arc length s in [0, length).
class WallLoop {
 public:
  WallLoop(double hx, double hy, const Vec2& start) {
    const Vec2 ccw[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
    int first = 0;
    for (int i = 1; i < 4; ++i)
      if ((ccw[i] - start).norm() < (ccw[first] - start).norm()) first = i;
    for (int k = 0; k < 4; ++k) corners_[k] = ccw[(first + k) % 4];
    for (int k = 0; k < 4; ++k) length_ += side(k);
  }
  double length() const { return length_; }
  const Vec2& first() const { return corners_[0]; }
  // The arc length of a point on the loop (the nearest point of it, for one off it).
  double arcOf(const Vec2& p) const {
    double s = 0, best = std::numeric_limits<double>::infinity(), arc = 0;
    for (int k = 0; k < 4; ++k) {
      const SegmentProjection pr = projectOntoSegment(p, corners_[k], corners_[(k + 1) % 4]);
      if (pr.distance < best) best = pr.distance, arc = s + pr.t * side(k);
      s += side(k);
    }
    return arc;
  }
  // How far along the loop (counter-clockwise) `to` lies ahead of `from`, in [0, length).
  double ahead(double from, double to) const {
    const double d = std::fmod(to - from, length_);
    return d < 0 ? d + length_ : d;
  }
  // Appends the waypoints of driving along the loop from arc `from` to arc `to` (to >= from, may
  // exceed one turn's length): the corners passed, then the point at `to`.
  void follow(double from, double to, std::vector<Vec2>& out) const {
    double s = std::floor(from / length_) * length_;
    while (s < to)
      for (int k = 0; k < 4 && s < to; ++k) {
        s += side(k);
        if (s > from + 1e-9 && s < to - 1e-9) out.push_back(corners_[(k + 1) % 4]);
      }
    out.push_back(pointAt(to));
  }

 private:
  double side(int k) const { return (corners_[(k + 1) % 4] - corners_[k]).norm(); }
  Vec2 pointAt(double arc) const {
    double s = ahead(0, arc);
    for (int k = 0; k < 4; ++k) {
      if (s <= side(k) + 1e-12) return corners_[k] + (corners_[(k + 1) % 4] - corners_[k]) * (s / side(k));
      s -= side(k);
    }
    return corners_[0];
  }
  Vec2 corners_[4];
  double length_ = 0;
};

// A default lane across the room: its two ends on the loop, and the one it must be entered at (-1:
// either; its second pass: the other).
struct Lane {
  std::array<Vec2, 2> ends;
  int entry = -1;
};

// Which lane's end the car meets first driving on along the loop from arc `at`, at least `least`
// ahead (an end nearer than that counts a lap later).
struct LaneEntry {
  std::size_t lane = 0;
  int end = 0;
  double ahead = 0;  // (m) along the loop from `at`
};
LaneEntry nearestEntryAhead(const WallLoop& loop, const std::vector<Lane>& lanes, double at, double least) {
  LaneEntry best{0, 0, std::numeric_limits<double>::infinity()};
  for (std::size_t k = 0; k < lanes.size(); ++k)
    for (int e = 0; e < 2; ++e) {
      if (lanes[k].entry >= 0 && lanes[k].entry != e) continue;
      double ahead = loop.ahead(at, loop.arcOf(lanes[k].ends[std::size_t(e)]));
      while (ahead < least) ahead += loop.length();
      if (ahead < best.ahead) best = {k, e, ahead};
    }
  return best;
}

}  // namespace

MappingRouteOptions MappingRouteOptions::readFrom(ConfigSection& sec, const world::Scenario& s) {
  MappingRouteOptions o;
  o.route_margin = sec.number("route_margin", o.route_margin, NumberRule::positiveValue());
  o.lane_spacing = sec.number("lane_spacing", o.lane_spacing, NumberRule::positiveValue());
  o.closing_length = sec.number("closing_length", o.closing_length, NumberRule::between(0, 100));
  o.lane_passes = int(sec.integer("lane_passes", o.lane_passes, 1, 2));
  o.min_coverage = sec.number("min_coverage", o.min_coverage, NumberRule::between(0, 1));
  const std::vector<double> xy = sec.numbers("route", {}, 0, 2000, "x1 y1 x2 y2 ... (m)");
  if (xy.size() % 2 != 0) sec.fail("route", "needs pairs of numbers (x y), got " + std::to_string(xy.size()) + " numbers");
  for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
    const Vec2 p{xy[i], xy[i + 1]};
    if (blocked(s, p, s.car.safe_radius))
      sec.fail("route", "waypoint " + std::to_string(i / 2 + 1) + " (" + formatNumber(p.x) + ", " + formatNumber(p.y) +
                            ") is inside an obstacle or closer than the car's safe radius to it or to a wall");
    o.route.push_back(p);
  }
  const std::string strategy = sec.choice("strategy", o.route.empty() ? "explore" : "route", {"explore", "route"});
  if (strategy == "explore" && !o.route.empty()) sec.fail("strategy", "explore takes no route (drop route, or set strategy = route)");
  o.strategy = strategy == "explore" ? Strategy::Explore : Strategy::Route;
  return o;
}

std::vector<Vec2> mappingRoute(const world::Scenario& s, const MappingRouteOptions& o) {
  if (!o.route.empty()) return o.route;
  const double hx = s.room.size_x / 2 - o.route_margin, hy = s.room.size_y / 2 - o.route_margin;
  if (hx <= 0 || hy <= 0) return {};  // the margin leaves no room for a loop
  const WallLoop loop(hx, hy, s.car.start.position());
  // The loop along the walls, from the corner nearest the start round to it again.
  std::vector<Vec2> candidates{loop.first()};
  loop.follow(0, loop.length(), candidates);
  // The lanes: across the room along y at each x offset, then along x at each y offset.
  std::vector<Lane> lanes;
  for (double x : laneOffsets(hx, o.lane_spacing)) lanes.push_back({{Vec2{x, -hy}, Vec2{x, hy}}});
  for (double y : laneOffsets(hy, o.lane_spacing)) lanes.push_back({{Vec2{-hx, y}, Vec2{hx, y}}});
  // Each lane is entered from the loop at the first of its ends ahead (counter-clockwise), and after
  // it the car goes on along the loop the way the loop went, at least `closing_length`: what it sees
  // there it saw before from the same side, so the tracker closes a loop at the end of every lane
  // (a lane driven once keeps its drift otherwise: measured, up to 9 cm and 1.7 degrees,
  // docs/mapping.md).
  double at = 0;  // where on the loop the car is (arc length)
  for (bool firstLane = true; !lanes.empty(); firstLane = false) {
    const double least = firstLane ? 0.0 : o.closing_length;  // the loop itself came before the first
    const LaneEntry next = nearestEntryAhead(loop, lanes, at, least);
    const Lane lane = lanes[next.lane];
    const Vec2 exit = lane.ends[std::size_t(1 - next.end)];
    loop.follow(at, at + next.ahead, candidates);  // to the lane's entry
    candidates.push_back(exit);
    at = loop.arcOf(exit);
    lanes.erase(lanes.begin() + long(next.lane));
    // Both ways: the same lane again later, entered at its other end (its other side's views).
    if (o.lane_passes == 2 && lane.entry < 0) lanes.push_back({lane.ends, 1 - next.end});
  }
  // Round the loop to its first corner, the start's, and `closing_length` on: the last loop closure
  // where the map began.
  loop.follow(at, at + loop.ahead(at, 0) + o.closing_length, candidates);
  // Free waypoints only, none right where the car already is.
  std::vector<Vec2> route;
  Vec2 last = s.car.start.position();
  for (const Vec2& p : candidates) {
    if (blocked(s, p, s.car.safe_radius) || (p - last).norm() < 0.5) continue;
    route.push_back(p);
    last = p;
  }
  return route;
}

}  // namespace lightnav::studies
