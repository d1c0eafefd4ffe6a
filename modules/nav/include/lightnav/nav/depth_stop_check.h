#pragma once
// The last line of safety, trusting the camera over the map and the pose estimate: what the depth
// camera sees in the car's path ahead is there. Each depth frame is turned into the points that lie
// at heights the car can hit, through the camera's mount and the car's wheel odometry only (no pose
// estimate, no map involved). Each frame replaces what the previous ones saw where it sees the whole
// height band itself; elsewhere (nearer than that, or beside its view) their points are kept for up
// to `memory` seconds: what comes too close for the depth camera as the car nears it is still there.
// A forward speed command is capped to what stops the car short of the nearest such point on the arc
// it is driving (braking at `deceleration` after `latency`), so the car halts before contact whatever
// the band planned. Turning in place and standing are never capped.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/common/geometry.h"
#include "lightnav/render/rgbd_frame.h"

namespace lightnav::nav {

struct DepthStopOptions {
  bool enabled = true;          // stop_check
  double margin = 0.05;         // the swept path: the car's width plus this on each side (m)
  double standoff = 0.05;       // the car stops this far short of what it sees (m)
  double deceleration = 1.0;    // the braking the cap allows for (m/s^2)
  double latency = 0.1;         // from the frame to the command taking effect (s): a control cycle and a frame's age
  double z_min = 0.05;          // lowest point that counts (m): above the floor's noise
  double z_max = 0.5;           // highest point that counts (m): what a car this low can hit
  double range = 1.5;           // points farther ahead than this are not kept (m)
  // Points out of the newest frame's view are kept this long at most (s): a box the car halted in
  // front of stays there while it waits; a mover that left points there holds the car till it turns.
  double memory = 30.0;
  double min_depth = 0.2;       // the depth camera's minimum range (m): nearer, a frame sees nothing
  int pixel_stride = 4;         // every n-th depth pixel in both image directions
  // One point is kept per square cell of this side (the newest seen there, at its own position), so
  // what the camera sees again and again (a wall beside the car while it turns) is kept once:
  // without it a turn in place kept over a million points, each checked every cycle (m).
  double point_cell = 0.02;

  // Reads and validates [stop_check] (docs/scenario-format.md); unknown keys and out-of-range values
  // are Errors naming [stop_check] KEY.
  static DepthStopOptions load(const Config& config);
};

class DepthStopCheck {
 public:
  // A car `length` x `width` (m), its body centred on its pose.
  DepthStopCheck(double length, double width, const DepthStopOptions& options);

  // Keeps the frame's points at obstacle heights (through frame.sensor_on_car), placed by `odometry`,
  // the car's odometry pose when the frame was taken, in place of the kept points it sees itself.
  void addFrame(const render::RgbdFrame& frame, const Pose2& odometry);
  // How far the car's front, at odometry pose `odometry`, can go along the arc of (v, omega) before
  // it meets one of the kept points (m; infinite if none is in the swept path, 0 if one already is).
  double freeDistance(const Pose2& odometry, double v, double omega) const;
  // v capped so the car can brake to a stop `standoff` short of that point: v itself when nothing is
  // in the way, when v <= 0 or when disabled.
  double cappedSpeed(const Pose2& odometry, double v, double omega) const;
  bool enabled() const { return options_.enabled; }
  std::size_t keptPoints() const { return seen_.size(); }

 private:
  double half_length_, half_width_;
  DepthStopOptions options_;
  struct Seen {
    Vec2 p;    // at an obstacle height, in the odometry frame
    double t;  // the time of the frame that saw it (s)
  };
  std::vector<Seen> seen_;                              // at most one per point_cell square
  std::unordered_map<std::uint64_t, std::size_t> cell_slot_;  // keepOnePerCell's scratch: cell -> index in seen_
  void keepOnePerCell();
};

}  // namespace lightnav::nav
