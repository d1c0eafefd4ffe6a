#pragma once
// Small 2D geometry value types and helpers (SI units, radians, world frame x right / y up).
// MRPT poses are used at module boundaries that need them; these are for the hot inner loops.
#include <array>
#include <cmath>
#include <vector>

namespace lightnav {

constexpr double kPi = 3.14159265358979323846;
inline double deg2rad(double d) { return d * kPi / 180.0; }
inline double rad2deg(double r) { return r * 180.0 / kPi; }

// Wraps an angle to (-pi, pi].
inline double wrapToPi(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0) a += 2.0 * kPi;
  return a - kPi;
}

struct Vec2 {
  double x = 0, y = 0;
  Vec2 operator+(const Vec2& o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(const Vec2& o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  double dot(const Vec2& o) const { return x * o.x + y * o.y; }
  double cross(const Vec2& o) const { return x * o.y - y * o.x; }
  double norm() const { return std::hypot(x, y); }
};

// A planar pose: position (m) and heading theta (rad, counter-clockwise from +x).
struct Pose2 {
  double x = 0, y = 0, theta = 0;
  Vec2 position() const { return {x, y}; }
};

// An oriented rectangle: centre (m), full length along its yaw axis and width across it (m).
struct OrientedRect {
  Vec2 center;
  double length = 0, width = 0, yaw = 0;
  std::array<Vec2, 4> corners() const;  // counter-clockwise
};

struct Circle {
  Vec2 center;
  double radius = 0;
};

// Half the diagonal of a length x width rectangle: the radius of the circle that encloses it.
inline double halfDiagonal(double length, double width) { return std::hypot(length / 2, width / 2); }

// The point of segment [a, b] nearest to p: its parameter t in [0, 1] from a to b (0 for a
// degenerate segment) and its distance from p.
struct SegmentProjection {
  double t = 0;
  double distance = 0;
};
SegmentProjection projectOntoSegment(const Vec2& p, const Vec2& a, const Vec2& b);

// Distance from point p to segment [a, b].
inline double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) { return projectOntoSegment(p, a, b).distance; }

// True if p lies inside (or on) the rectangle.
bool rectContains(const OrientedRect& r, const Vec2& p);

// Distance from p to the rectangle (0 inside).
double pointRectDistance(const Vec2& p, const OrientedRect& r);

// Exact distance between two rectangles (0 when they touch or overlap).
double rectRectDistance(const OrientedRect& a, const OrientedRect& b);

// Exact distance between a rectangle and a disc (0 when they touch or overlap).
double rectCircleDistance(const OrientedRect& r, const Circle& c);

// Length of a polyline.
double polylineLength(const std::vector<Vec2>& pts);

}  // namespace lightnav

namespace lightnav {

// A unit quaternion (x, y, z, w), as TUM trajectory files write rotations.
struct Quaternion {
  double x = 0, y = 0, z = 0, w = 1;
};

// The quaternion of the rotation whose matrix has these columns (orthonormal, right-handed).
Quaternion quaternionFromColumns(const std::array<double, 3>& c0, const std::array<double, 3>& c1,
                                 const std::array<double, 3>& c2);

}  // namespace lightnav
