#include "lightnav/nav/mapping_route.h"

#include <algorithm>
#include <cmath>

#include "lightnav/common/text.h"

namespace lightnav::nav {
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

}  // namespace

MappingRouteOptions MappingRouteOptions::readFrom(ConfigSection& sec, const world::Scenario& s) {
  MappingRouteOptions o;
  o.route_margin = sec.number("route_margin", o.route_margin, NumberRule::positiveValue());
  o.lane_spacing = sec.number("lane_spacing", o.lane_spacing, NumberRule::positiveValue());
  const std::vector<double> xy = sec.numbers("route", {}, 0, 2000, "x1 y1 x2 y2 ... (m)");
  if (xy.size() % 2 != 0) sec.fail("route", "needs pairs of numbers (x y), got " + std::to_string(xy.size()) + " numbers");
  for (std::size_t i = 0; i + 1 < xy.size(); i += 2) {
    const Vec2 p{xy[i], xy[i + 1]};
    if (blocked(s, p, s.car.safe_radius))
      sec.fail("route", "waypoint " + std::to_string(i / 2 + 1) + " (" + formatNumber(p.x) + ", " + formatNumber(p.y) +
                            ") is inside an obstacle or closer than the car's safe radius to it or to a wall");
    o.route.push_back(p);
  }
  return o;
}

std::vector<Vec2> mappingRoute(const world::Scenario& s, const MappingRouteOptions& o) {
  if (!o.route.empty()) return o.route;
  const double hx = s.room.size_x / 2 - o.route_margin, hy = s.room.size_y / 2 - o.route_margin;
  std::vector<Vec2> candidates;
  // The loop along the walls, starting at the corner nearest the start, counter-clockwise.
  const Vec2 corners[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  const Vec2 start = s.car.start.position();
  int first = 0;
  for (int i = 1; i < 4; ++i)
    if ((corners[i] - start).norm() < (corners[first] - start).norm()) first = i;
  for (int k = 0; k <= 4; ++k) candidates.push_back(corners[(first + k) % 4]);
  // Lanes along y at each x offset (alternating direction), then along x at each y offset.
  bool up = true;
  for (double x : laneOffsets(hx, o.lane_spacing)) {
    candidates.push_back({x, up ? -hy : hy});
    candidates.push_back({x, up ? hy : -hy});
    up = !up;
  }
  bool right = true;
  for (double y : laneOffsets(hy, o.lane_spacing)) {
    candidates.push_back({right ? -hx : hx, y});
    candidates.push_back({right ? hx : -hx, y});
    right = !right;
  }
  // Free waypoints only, none right where the car already is.
  std::vector<Vec2> route;
  Vec2 last = start;
  for (const Vec2& p : candidates) {
    if (blocked(s, p, s.car.safe_radius) || (p - last).norm() < 0.5) continue;
    route.push_back(p);
    last = p;
  }
  return route;
}

}  // namespace lightnav::nav
