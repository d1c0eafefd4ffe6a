// Circle covers of oriented rectangles for the SRP planners (circle_cover.h).
#include "lightnav/mapping/circle_cover.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lightnav::mapping {

Circle enclosingCircle(const OrientedRect& r) { return {r.center, halfDiagonal(r.length, r.width)}; }

std::vector<Circle> coverWithCircles(const OrientedRect& r, int n) {
  if (n < 1) throw std::invalid_argument("coverWithCircles: n must be at least 1");
  // The long axis and the pieces' length along it.
  const bool alongYaw = r.length >= r.width;
  const double longSide = alongYaw ? r.length : r.width, shortSide = alongYaw ? r.width : r.length;
  const double axis = alongYaw ? r.yaw : r.yaw + kPi / 2;
  const Vec2 u{std::cos(axis), std::sin(axis)};
  const double piece = longSide / n, radius = std::hypot(piece / 2, shortSide / 2);
  std::vector<Circle> out;
  out.reserve(std::size_t(n));
  for (int i = 0; i < n; ++i) out.push_back({r.center + u * (-longSide / 2 + (i + 0.5) * piece), radius});
  return out;
}

std::vector<Circle> coverCircles(const OrientedRect& r, const CircleCoverOptions& o) {
  if (o.cover == CircleCover::Single) return {enclosingCircle(r)};
  const double longSide = std::max(r.length, r.width), shortSide = std::min(r.length, r.width);
  const int best = shortSide > 0 ? int(std::lround(longSide / shortSide)) : o.max_circles;
  return coverWithCircles(r, std::clamp(best, 1, o.max_circles));
}

}  // namespace lightnav::mapping
