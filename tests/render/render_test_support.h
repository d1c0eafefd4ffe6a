#pragma once
// Helpers of the render tests: scenarios from INI text, and an independent model of the true
// geometry (room planes, table parts, boxes) with its own double-precision ray caster to check
// rendered depth against. It re-derives the table's parts from the documented dimensions
// (scene_geometry.h), not from the renderer's code.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/render/rgbd_frame.h"
#include "lightnav/render/scene_geometry.h"
#include "lightnav/world/scenario.h"
#include "lightnav/world/scenario_loader.h"

namespace lightnav::render::test {

// A 10 x 10 x 2.5 m room with the car's camera at 0.25 m, looking level; `extra` adds sections.
inline world::Scenario scenarioFromText(const std::string& extra, const std::string& mount = "0.12 0 0.25 0") {
  const std::string text =
      "[scenario]\nname = test\nseed = 7\n"
      "[room]\nsize = 10 10\nwall_height = 2.5\n"
      "[car]\nstart = -4 -4 0\n"
      "[camera]\nmount = " + mount + "\n"
      "[target.t]\npose = 4 4\n" + extra;
  return world::scenarioFromConfig(Config::fromText(text, "test.ini"));
}

inline std::string paperRoomPath() { return std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini"; }

using Point = std::array<double, 3>;

// The direction (world) of the ray through image point (c, r), scaled to unit z-depth, by the
// pinhole model and MRPT's pose convention: R = Rz(yaw) Ry(pitch) Rx(roll) maps the body frame
// (x forward, y left, z up) to the world; the optical frame has x right (-y body), y down (-z body).
inline Point rayOf(const RgbdFrame& f, double c, double r) {
  const Pose3& p = f.sensor_in_world;
  const double cy = std::cos(p.yaw), sy = std::sin(p.yaw), cp = std::cos(p.pitch), sp = std::sin(p.pitch);
  const double cr = std::cos(p.roll), sr = std::sin(p.roll);
  const double R[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                          {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                          {-sp, cp * sr, cp * cr}};
  const double x = (c - f.intrinsics.cx) / f.intrinsics.fx, y = (r - f.intrinsics.cy) / f.intrinsics.fy;
  const double body[3] = {1, -x, -y};
  Point d{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) d[i] += R[i][j] * body[j];
  return d;
}

// The world point of pixel (c, r) at z-depth z (m).
inline Point backProject(const RgbdFrame& f, int c, int r, double z) {
  const Point d = rayOf(f, c, r);
  return {f.sensor_in_world.x + z * d[0], f.sensor_in_world.y + z * d[1], f.sensor_in_world.z + z * d[2]};
}

// An axis-aligned box in an obstacle's frame (centre on the floor, x along its yaw).
struct LocalBox {
  double lo[3], hi[3];
};

// The solid parts of an obstacle in its own frame: a table's top, four apron boards and four legs
// (TableDimensions: legs at the corners inset by the overhang, apron flush with the legs' outer
// faces just under the top), one box for a box obstacle, none for a cylinder (tests check those
// on their own).
inline std::vector<LocalBox> partsOf(const world::Obstacle& o) {
  const double L = o.length / 2, W = o.width / 2, H = o.height;
  if (o.shape == world::ObstacleShape::Cylinder) return {};
  if (o.shape == world::ObstacleShape::Box) return {{{-L, -W, 0}, {L, W, H}}};
  const TableDimensions d = tableDimensionsFor(o);
  const double under = H - d.top_thickness, apron = under - d.apron_height;
  const double xo = L - d.overhang, yo = W - d.overhang, lw = d.leg_width, t = d.apron_thickness;
  return {{{-L, -W, under}, {L, W, H}},                  // top
          {{-xo, -yo, apron}, {xo, -yo + t, under}},     // apron boards
          {{-xo, yo - t, apron}, {xo, yo, under}},
          {{-xo, -yo, apron}, {-xo + t, yo, under}},
          {{xo - t, -yo, apron}, {xo, yo, under}},
          {{-xo, -yo, 0}, {-xo + lw, -yo + lw, under}},  // legs
          {{xo - lw, -yo, 0}, {xo, -yo + lw, under}},
          {{-xo, yo - lw, 0}, {-xo + lw, yo, under}},
          {{xo - lw, yo - lw, 0}, {xo, yo, under}}};
}

// Distance from a point to the surface of a box (inside or outside).
inline double distanceToBoxSurface(const Point& p, const LocalBox& b) {
  double outside2 = 0, inside = 1e9;
  bool in = true;
  for (int a = 0; a < 3; ++a) {
    const double d = std::max({b.lo[a] - p[a], 0.0, p[a] - b.hi[a]});
    outside2 += d * d;
    if (d > 0) in = false;
    inside = std::min({inside, p[a] - b.lo[a], b.hi[a] - p[a]});
  }
  return in ? inside : std::sqrt(outside2);
}

inline Point toObstacleFrame(const world::Obstacle& o, const Point& p, double t) {
  const Vec2 c = o.centerAt(t);
  const double cs = std::cos(o.yaw), sn = std::sin(o.yaw);
  return {cs * (p[0] - c.x) + sn * (p[1] - c.y), -sn * (p[0] - c.x) + cs * (p[1] - c.y), p[2]};
}

// Distance from a world point to the nearest true surface of the scene at time t, and whether that
// surface belongs to an obstacle.
struct NearestSurface {
  double distance = 1e9;
  bool onObstacle = false;
};
inline NearestSurface nearestSurface(const world::Scenario& s, const Point& p, double t = 0) {
  NearestSurface n;
  const world::Room& room = s.room;
  for (double d : {p[2], room.wall_height - p[2], p[0] - room.minX(), room.maxX() - p[0], p[1] - room.minY(),
                   room.maxY() - p[1]})
    n.distance = std::min(n.distance, std::abs(d));
  for (const auto& o : s.obstacles) {
    const Point local = toObstacleFrame(o, p, t);
    for (const auto& b : partsOf(o)) {
      const double d = distanceToBoxSurface(local, b);
      if (d < n.distance) n = {d, true};
    }
  }
  return n;
}

// The z-depth (m) of the nearest surface along the ray of image point (c, r) at time t, brute force
// over every room plane and obstacle part in double precision.
inline double trueDepth(const world::Scenario& s, const RgbdFrame& f, double c, double r, double t = 0) {
  const Point o = {f.sensor_in_world.x, f.sensor_in_world.y, f.sensor_in_world.z};
  const Point d = rayOf(f, c, r);
  double best = 1e18;
  const double lo[3] = {s.room.minX(), s.room.minY(), 0}, hi[3] = {s.room.maxX(), s.room.maxY(), s.room.wall_height};
  for (int a = 0; a < 3; ++a) {  // the camera is inside the room: the ray leaves it once
    if (d[a] > 0) best = std::min(best, (hi[a] - o[a]) / d[a]);
    if (d[a] < 0) best = std::min(best, (lo[a] - o[a]) / d[a]);
  }
  for (const auto& ob : s.obstacles) {
    const Point ol = toObstacleFrame(ob, o, t);
    const double cs = std::cos(ob.yaw), sn = std::sin(ob.yaw);
    const Point dl = {cs * d[0] + sn * d[1], -sn * d[0] + cs * d[1], d[2]};
    for (const auto& b : partsOf(ob)) {
      double tNear = -1e18, tFar = 1e18;
      for (int a = 0; a < 3; ++a) {
        if (dl[a] == 0) {
          if (ol[a] < b.lo[a] || ol[a] > b.hi[a]) tNear = 1e18;
          continue;
        }
        const double t1 = (b.lo[a] - ol[a]) / dl[a], t2 = (b.hi[a] - ol[a]) / dl[a];
        tNear = std::max(tNear, std::min(t1, t2));
        tFar = std::min(tFar, std::max(t1, t2));
      }
      if (tNear <= tFar && tNear > 0) best = std::min(best, tNear);
    }
  }
  return best;
}

}  // namespace lightnav::render::test
