#pragma once
// Faults injected into a simulated run ([faults] section, docs/scenario-format.md): camera frames
// lost, depth holes, motion blur, a lighting change, a kidnap (the car moved without the tracker
// knowing), and a car that believes a wrong map or a wrong start pose. Pure data:
// render::applyFrameFaults applies the frame faults, the simulated rig the kidnap, rig::applyMapFaults
// and rig::believedStart the wrong map and start.
// Every key is optional; with none set there is no fault.
#include <limits>
#include <optional>

#include "lightnav/common/config.h"
#include "lightnav/common/geometry.h"

namespace lightnav::world {

// [begin, end) in simulated time (s).
struct TimeWindow {
  double begin = 0;
  double end = std::numeric_limits<double>::infinity();
  bool contains(double t) const { return t >= begin && t < end; }
};

struct FaultSpec {
  double drop_probability = 0;             // chance that a camera frame is lost, each frame (0..1)
  std::optional<TimeWindow> drop_window;   // every frame captured in it is lost
  double depth_hole_fraction = 0;          // share of depth pixels zeroed, in round blobs (0..0.9)
  double depth_hole_radius_px = 12;        // mean blob radius (px); each blob's in [0.5, 1.5] x this
  double depth_holes_from = 0;             // (s) holes in frames captured from this time on
  int blur_length_px = 0;                  // horizontal motion-blur kernel length (px), 0/1: none
  TimeWindow blur_window;                  // blurred frames (default: always)
  double light_gain = 1;                   // colour intensity x gain + offset, clamped to 0..255, ...
  double light_offset = 0;                 // ... (intensity levels) ...
  double light_from = 0;                   // ... in frames captured from this time on (s)
  std::optional<double> kidnap_time;       // (s) the car is moved at the first physics step at or after it ...
  Pose2 kidnap_pose;                       // ... to this pose (m, m, rad)
  double map_shift = 0;                    // (m) one obstacle of the car's map, drawn, moved this far (drawn direction)
  int map_drop = 0;                        // this many other obstacles, drawn, left out of the car's map
  double pose_offset = 0;                  // (m) the car believes it starts this far off (drawn direction; vslam)

  bool dropsFrames() const { return drop_probability > 0 || drop_window.has_value(); }
  bool changesFrames() const;  // any fault that alters a delivered frame's pixels
  bool wrongBelief() const { return map_shift > 0 || map_drop > 0 || pose_offset > 0; }
  bool any() const { return dropsFrames() || changesFrames() || kidnap_time.has_value() || wrongBelief(); }

  // Reads [faults] (absent: no fault). Throws lightnav::Error naming [faults] KEY for a bad value.
  // Whether kidnap_pose is free in the room is checked with the scenario (scenarioFromConfig).
  static FaultSpec load(const Config& config);
};

}  // namespace lightnav::world
