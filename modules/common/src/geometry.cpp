#include "lightnav/common/geometry.h"

#include <algorithm>

namespace lightnav {

std::array<Vec2, 4> OrientedRect::corners() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double hl = length / 2, hw = width / 2;
  const Vec2 ax{c * hl, s * hl}, ay{-s * hw, c * hw};
  return {center - ax - ay, center + ax - ay, center + ax + ay, center - ax + ay};
}

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + ab * t)).norm();
}

bool rectContains(const OrientedRect& r, const Vec2& p) {
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  const Vec2 d = p - r.center;
  const double lx = c * d.x + s * d.y, ly = -s * d.x + c * d.y;
  return std::abs(lx) <= r.length / 2 && std::abs(ly) <= r.width / 2;
}

double pointRectDistance(const Vec2& p, const OrientedRect& r) {
  const double c = std::cos(r.yaw), s = std::sin(r.yaw);
  const Vec2 d = p - r.center;
  const double lx = std::abs(c * d.x + s * d.y) - r.length / 2;
  const double ly = std::abs(-s * d.x + c * d.y) - r.width / 2;
  return std::hypot(std::max(lx, 0.0), std::max(ly, 0.0));
}

double polylineLength(const std::vector<Vec2>& pts) {
  double L = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) L += (pts[i] - pts[i - 1]).norm();
  return L;
}

}  // namespace lightnav
