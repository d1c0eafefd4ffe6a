#pragma once
// Detects a stall: the distance to the goal has not improved by `min_progress` within `window`
// seconds. Used by planner rollouts and by the navigation loop to report a deadlock.
#include <limits>

namespace lightnav::planning {

class ProgressMonitor {
 public:
  ProgressMonitor(double window_s, double min_progress_m) : window_(window_s), min_progress_(min_progress_m) {}
  // Feeds the distance to goal at time t; returns true once the robot is stalled.
  bool update(double t, double distance_to_goal) {
    if (distance_to_goal < best_ - min_progress_) {
      best_ = distance_to_goal;
      best_time_ = t;
    }
    if (best_time_ < 0) {
      best_ = distance_to_goal;
      best_time_ = t;
    }
    return t - best_time_ > window_;
  }

 private:
  double window_, min_progress_;
  double best_ = std::numeric_limits<double>::infinity();
  double best_time_ = -1;
};

}  // namespace lightnav::planning
