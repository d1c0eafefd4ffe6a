#pragma once
// Parameters of the Voronoi-roadmap baseline, section [planner.voronoi] (docs/scenario-format.md,
// docs/baselines.md): the generalised Voronoi diagram of the rasterised map, searched for the
// shortest skeleton path, followed by a pure-pursuit controller on the unicycle.
#include "lightnav/common/config.h"

namespace lightnav::planning {

struct VoronoiOptions {
  double dt = 0.05;             // rollout step of the global plan (s)
  double resolution = 0.05;     // grid cell size of the rasterised obstacles and walls (m)
  // Moving-average window over the grid path, to take the staircase out of diagonal skeleton edges
  // and round its corners a little; a smoothed point is kept only if it stays drivable (m, 0: off).
  double smoothing = 1.0;
  double lookahead = 0.5;       // pure pursuit look-ahead distance along the path (m)
  double turn_in_place_deg = 45;  // turn on the spot while the look-ahead point is farther off the heading (deg)
  double turn_gain = 2.0;       // in-place turning: omega = turn_gain * bearing error, saturated (1/s)
  double goal_slowdown = 0.5;   // distance to the goal within which v falls linearly to 0 (m)
  double final_turn_gain = 1.5; // in-place turn to a target heading: omega = gain * error (1/s)

  // Reads and validates [planner.voronoi] (unknown keys are errors).
  static VoronoiOptions load(const Config& config);
};

}  // namespace lightnav::planning
