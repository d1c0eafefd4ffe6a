#pragma once
// The scenario model: room, obstacles, car, camera, targets and run settings, as loaded from a
// scenario INI file (docs/scenario-format.md). Pure data and validation: no physics, no rendering.
// Units SI; angles in radians here (the INI file uses degrees, keys say so).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/common/geometry.h"
#include "lightnav/world/faults.h"

namespace lightnav::world {

// A closed rectangular room centred on the origin, walled on all four sides.
struct Room {
  double size_x = 10.0;      // inner extent along x (m)
  double size_y = 10.0;      // inner extent along y (m)
  double wall_height = 2.5;  // (m)
  double minX() const { return -size_x / 2; }
  double maxX() const { return size_x / 2; }
  double minY() const { return -size_y / 2; }
  double maxY() const { return size_y / 2; }
};

struct CarSpec {
  double length = 0.30;       // body length along its heading (m)
  double width = 0.20;        // body width (m)
  double safe_radius = 0.25;  // r_s of the paper: the car as seen by the planners (m)
  double v_max = 0.5;         // forward speed limit (m/s); the car does not reverse
  double omega_max = 1.0;     // turn-rate limit (rad/s)
  Pose2 start;                // start pose (m, m, rad)
};

// A pinhole RGB-D camera on the car (defaults: Intel RealSense D435i colour+depth pair).
struct CameraSpec {
  int width = 640;            // (px)
  int height = 480;           // (px)
  double hfov = deg2rad(69);  // horizontal field of view (rad)
  double rate_hz = 30;        // frame rate (Hz)
  double mount_x = 0.12, mount_y = 0.0, mount_z = 0.25;  // position on the car (m, car frame)
  double mount_pitch = 0.0;   // (rad), positive looks down
};

enum class ObstacleShape { Table, Box, Cylinder };
const char* toString(ObstacleShape s);  // "table" | "box" | "cylinder", as the INI file spells it

struct Obstacle {
  std::string name;
  ObstacleShape shape = ObstacleShape::Box;
  Vec2 center;               // (m) at t = 0
  double length = 1.0;       // along its yaw axis (m); cylinder: diameter
  double width = 1.0;        // (m); cylinder: diameter
  double height = 0.75;      // (m)
  double yaw = 0.0;          // (rad)
  bool mapped = true;        // false: absent from the prior map
  std::vector<Vec2> path;    // waypoints of a moving obstacle (empty: static)
  double speed = 0.0;        // along the path (m/s)
  // > 0: a random walker within this distance of `center` (m); its path is drawn at load time from the
  // scenario seed (random waypoints in that disc, legs clear of the static obstacles).
  double walk_radius = 0.0;

  bool isMoving() const { return path.size() >= 2 && speed > 0; }
  // Centre at time t (s): a moving obstacle shuttles back and forth along its waypoints.
  Vec2 centerAt(double t) const;
  // Ground footprint at time t: the full rectangle (a table blocks the car over its whole footprint).
  OrientedRect footprintAt(double t) const;
  // Distance (m) from point p to the footprint at time t, 0 inside (cylinders as discs).
  double distanceAt(const Vec2& p, double t) const;
};

struct Target {
  std::string name;
  Vec2 position;                // (m)
  std::optional<double> yaw;    // (rad) if the target fixes a final heading
};

struct RunSpec {
  std::string localization = "truth";   // truth | vslam
  std::string planner = "cbf";          // cbf | apf | voronoi
  std::string local_planner = "none";   // a registered local planner (lightnav::nav): teb | none
  double max_time = 120;                // simulated time limit (s)
  double control_rate_hz = 20;          // controller rate (Hz)
  double physics_rate_hz = 100;         // Box2D step rate (Hz), a multiple of the control rate
  double goal_tolerance = 0.10;         // distance at which the target counts as reached (m)
  double goal_yaw_tolerance = deg2rad(10);  // heading tolerance when the target has a yaw (rad)
  bool stop_on_collision = true;        // end the run at the first contact
  double deadlock_time = 5.0;           // no progress for this long counts as a deadlock (s)
  // localization = vslam: from a camera frame's capture until its pose estimate is used (s): the time
  // a tracker on the car's computer takes, simulated; it also lets the tracker run beside the loop.
  double tracking_latency = 0.05;
  // Threads of the drive's loop: 0 = one per hardware thread; with 2 or more the camera tracker runs
  // on a thread of its own (the same results); 1 = tracking on the control thread.
  int threads = 0;
  std::string target;                   // the target a run drives to unless told otherwise (default: the first)
};

struct Scenario {
  std::string source;      // the file it came from (for messages)
  std::string name = "scenario";
  std::uint64_t seed = 1;
  Room room;
  CarSpec car;
  CameraSpec camera;
  std::vector<Obstacle> obstacles;
  std::vector<Target> targets;
  RunSpec run;
  // [faults], read and checked once by the loader (none for a scenario built in code).
  FaultSpec faults;
  // The whole configuration, for the algorithm sections ([planner.cbf], [vslam], [teb], ...), which
  // each algorithm's options struct reads and validates itself.
  Config config;

  const Target* findTarget(const std::string& name) const;
};

}  // namespace lightnav::world
