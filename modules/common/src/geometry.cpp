#include "lightnav/common/geometry.h"

#include <algorithm>
#include <limits>

namespace lightnav {

std::array<Vec2, 4> OrientedRect::corners() const {
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double hl = length / 2, hw = width / 2;
  const Vec2 ax{c * hl, s * hl}, ay{-s * hw, c * hw};
  return {center - ax - ay, center + ax - ay, center + ax + ay, center - ax + ay};
}

SegmentProjection projectOntoSegment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.dot(ab);
  SegmentProjection r;
  r.t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  r.distance = (p - (a + ab * r.t)).norm();
  return r;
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

double rectRectDistance(const OrientedRect& a, const OrientedRect& b) {
  const auto ca = a.corners(), cb = b.corners();
  // Convex polygons overlap iff a corner of one lies inside the other or two edges cross; when they
  // are apart, the distance is attained between a corner of one and an edge of the other.
  for (const auto& p : ca)
    if (rectContains(b, p)) return 0.0;
  for (const auto& p : cb)
    if (rectContains(a, p)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Vec2 a0 = ca[i], a1 = ca[(i + 1) % 4];
    for (int j = 0; j < 4; ++j) {
      const Vec2 b0 = cb[j], b1 = cb[(j + 1) % 4];
      const double d1 = (a1 - a0).cross(b0 - a0), d2 = (a1 - a0).cross(b1 - a0);
      const double d3 = (b1 - b0).cross(a0 - b0), d4 = (b1 - b0).cross(a1 - b0);
      if (((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0))) return 0.0;  // edges cross
      d = std::min({d, pointSegmentDistance(a0, b0, b1), pointSegmentDistance(b0, a0, a1)});
    }
  }
  return d;
}

double rectCircleDistance(const OrientedRect& r, const Circle& c) {
  return std::max(0.0, pointRectDistance(c.center, r) - c.radius);
}

double polylineLength(const std::vector<Vec2>& pts) {
  double L = 0;
  for (std::size_t i = 1; i < pts.size(); ++i) L += (pts[i] - pts[i - 1]).norm();
  return L;
}

Quaternion quaternionFromColumns(const std::array<double, 3>& c0, const std::array<double, 3>& c1,
                                 const std::array<double, 3>& c2) {
  // R(i, j) = column j, row i. Shepperd's method: pick the largest diagonal term for stability.
  const double r00 = c0[0], r11 = c1[1], r22 = c2[2];
  Quaternion q;
  const double tr = r00 + r11 + r22;
  if (tr > 0) {
    const double s = std::sqrt(tr + 1.0) * 2;
    q = {(c1[2] - c2[1]) / s, (c2[0] - c0[2]) / s, (c0[1] - c1[0]) / s, 0.25 * s};
  } else if (r00 > r11 && r00 > r22) {
    const double s = std::sqrt(1.0 + r00 - r11 - r22) * 2;
    q = {0.25 * s, (c1[0] + c0[1]) / s, (c2[0] + c0[2]) / s, (c1[2] - c2[1]) / s};
  } else if (r11 > r22) {
    const double s = std::sqrt(1.0 + r11 - r00 - r22) * 2;
    q = {(c1[0] + c0[1]) / s, 0.25 * s, (c2[1] + c1[2]) / s, (c2[0] - c0[2]) / s};
  } else {
    const double s = std::sqrt(1.0 + r22 - r00 - r11) * 2;
    q = {(c2[0] + c0[2]) / s, (c2[1] + c1[2]) / s, 0.25 * s, (c0[1] - c1[0]) / s};
  }
  if (q.w < 0) q = {-q.x, -q.y, -q.z, -q.w};  // one sign, so files compare byte for byte
  return q;
}

}  // namespace lightnav
