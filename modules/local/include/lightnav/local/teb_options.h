#pragma once
// Parameters of the Timed-Elastic-Band local planner, section [teb] (docs/scenario-format.md, docs/teb.md).
// Names follow teb_local_planner where the meaning is the same. Velocity limits are not here: they are
// the vehicle's (LocalProblem::vehicle; v_min = 0, the band never reverses).
#include <string>

#include "lightnav/common/config.h"

namespace lightnav::local {

struct TebOptions {
  // --- band ---
  double dt_ref = 0.3;          // desired time between consecutive poses (s)
  double dt_hysteresis = 0.1;   // a pose is inserted above dt_ref + this and removed below dt_ref - this (s)
  double dt_min = 0.02;         // lower bound of every time interval (s); keeps velocities finite
  double dt_max = 2.0;          // upper bound of every time interval (s); lets the band wait
  // Longest allowed segment between consecutive poses (m, hard). Obstacle distances are constrained at
  // the poses only; this bounds how deep a segment can cut into an obstacle's clearance between two
  // poses that both keep it (R - sqrt(R^2 - (d/2)^2) for a clearance radius R: 9 mm at R = 0.4 m) and
  // stops the band tunnelling through an obstacle.
  double max_pose_separation = 0.17;
  int min_samples = 3;          // fewest poses in the band, start and end included
  int max_samples = 60;         // most poses in the band
  double max_global_plan_lookahead_dist = 2.0;  // the band ends this far along the reference (m)
  // A warm band is dropped and rebuilt along the reference when the car is farther than this from it
  // (a jump in localisation) or the end moved farther than this since the last cycle (m).
  double reinit_distance = 0.5;

  // --- limits (hard constraints) ---
  double acc_lim_x = 0.5;       // |linear acceleration| (m/s^2), also from the start speed and, at the goal, to rest
  double acc_lim_theta = 1.0;   // |angular acceleration| (rad/s^2)
  double min_obstacle_dist = 0.25;  // required distance from the car's centre to an obstacle's boundary (m);
                                    // the caller turns it into LocalProblem::clearance
  double obstacle_range = 1.5;  // obstacles whose boundary is farther than this from every pose of the
                                // initial band are left out; so are (pose, obstacle) pairs beyond it (m)

  // --- objective weights ---
  double weight_optimaltime = 1.0;   // on the band's duration sum(dt) (1/s)
  // Pins the spacing of the poses, which the time-optimal objective leaves free (at v_max any spacing
  // gives the same duration): on squared deviations of each dt from dt_ref (1/s^2).
  double weight_dt_ref = 1.0;
  // On squared cross-track distance of each pose to the reference (1/m^2). Off by default, as
  // teb_local_planner's via-points are: the band still ends on the reference, the hard clearance
  // keeps it off obstacles, and pulling it onto the reference against an obstacle costs Ipopt about
  // twice the iterations (docs/teb.md, "Following the reference").
  double weight_viapoint = 0.0;
  double weight_acc_lim_x = 0.1;     // smoothness: on squared linear accelerations (s^4/m^2)
  double weight_acc_lim_theta = 0.1; // smoothness: on squared angular accelerations (s^4/rad^2)

  // --- solver ---
  int max_iterations = 100;     // Ipopt max_iter per cycle
  double solver_tolerance = 1e-4;  // Ipopt tol (optimality) and the constraint violation accepted (SI units)
  bool warm_start = true;       // start each cycle from the previous band (pruned and resized)
  // Ipopt's Hessian: true, the exact Hessian of the Lagrangian (sparse, from the element functions);
  // false, Ipopt's limited-memory quasi-Newton approximation. docs/teb.md compares them.
  bool exact_hessian = true;
  // Ipopt's linear solver for its KKT systems: "ldl", lightnav's sparse LDL' (modules/ldl, microseconds
  // per factorization on these banded systems); "mumps", Ipopt's MUMPS (about 2 ms fixed cost per
  // factorization here). docs/teb.md compares them.
  std::string linear_solver = "ldl";

  // Reads and validates [teb] (unknown keys and out-of-range values are Errors naming [teb] KEY).
  static TebOptions load(const Config& config);
};

}  // namespace lightnav::local
