#pragma once
// Measures of one run (metrics.json, README.md), from the ground truth the run
// recorder saw. Smoothness measures are over the commanded turn rate.
#include <string>
#include <vector>

#include "lightnav/common/geometry.h"

namespace lightnav::nav {

// One row of trajectory.csv: the true state at a control cycle, the command sent from it and, with
// vslam, the estimated pose the command was computed from.
struct RunSample {
  double t = 0;
  Pose2 pose;               // true pose
  double v = 0, omega = 0;  // command
  double min_h = 0;         // min_i h_i of the planner's SRP circles at the true centre
  double clearance = 0;     // exact car-footprint clearance (m)
  bool has_estimate = false;  // localization = vslam: the pose the controller saw ...
  Pose2 estimate;             // ... (the tracker's, carried to t)
};

struct OmegaStats {
  int sign_changes = 0;      // sign flips of omega outside a +-deadband (oscillation)
  double max_abs = 0;        // (rad/s)
  double rms_rate = 0;       // RMS of d omega / dt (rad/s^2)
};

// `deadband` (rad/s): turn rates smaller than this count as "straight" and do not flip the sign.
OmegaStats omegaStats(const std::vector<RunSample>& samples, double deadband = 0.05);

double drivenPathLength(const std::vector<RunSample>& samples);

}  // namespace lightnav::nav
