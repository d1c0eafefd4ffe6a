#pragma once
// Parameters of the artificial potential field baseline, section [planner.apf]
// (docs/scenario-format.md, docs/baselines.md). Khatib's potentials, with d the distance from the
// car's centre to the goal and rho_i the distance from the centre to obstacle i's footprint (or a
// wall) minus the safe radius r_s:
//   U_att = 1/2 k_att d^2                           for d <= d*
//         = k_att d* d - 1/2 k_att d*^2             for d >  d*   (conic: constant pull far away)
//   U_rep = 1/2 k_rep (1/rho_i - 1/rho0)^2          for rho_i <= rho0, else 0
// Potentials are in m^2 (k_att is dimensionless, k_rep in m^4); the controller uses only the
// direction of the force -grad U, so only the ratio k_rep / k_att shapes the path.
#include "lightnav/common/config.h"

namespace lightnav::planning {

struct ApfOptions {
  double dt = 0.05;              // rollout step of the global plan (s)
  double k_att = 1.0;            // attractive gain (-)
  double switch_distance = 1.0;  // d*: quadratic inside, conic outside (m)
  double k_rep = 0.005;          // repulsive gain (m^4)
  double influence = 0.75;       // rho0: obstacles farther than this (beyond r_s) do not repel (m)
  // rho is clamped to at least this in the repulsive term, so the force stays finite (and still
  // pushes outward) if a step ends inside the safety margin (m).
  double min_distance = 0.01;
  bool walls = true;             // the room walls repel like obstacles
  double k_heading = 2.0;        // omega = k_heading * heading error, saturated at omega_max (1/s)
  // v = v_max * max(0, cos(heading error)) * min(1, d / goal_slowdown): no forward motion while
  // the force points more than 90 degrees away from the heading.
  double goal_slowdown = 0.5;    // distance to the goal within which v falls linearly to 0 (m)
  double final_turn_gain = 1.5;  // in-place turn to a target heading: omega = gain * error (1/s)

  // Reads and validates [planner.apf] (unknown keys are errors).
  static ApfOptions load(const Config& config);
};

}  // namespace lightnav::planning
