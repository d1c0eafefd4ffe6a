#pragma once
// Parameters of the CLF-CBF-QP-SRP planner, section [planner.cbf] (docs/scenario-format.md).
// The paper's QP (eq. 23):
//   min_{u, delta}  1/2 u'Hu + p delta^2 + (u - u_l)'Q(u - u_l)
//   s.t.  L_f V + L_g V u + K(V) <= delta          (CLF, relaxed)
//         L_f h_i + L_g h_i u + alpha(h_i) >= 0    (CBF per SRP circle, hard)
//         u_min <= u <= u_max
// with V = e P e', K(V) = clf_rate sqrt(V) (or clf_rate V), alpha(h) = cbf_rate h.
#include <string>

#include "lightnav/common/config.h"

namespace lightnav::planning {

struct CbfOptions {
  double dt = 0.05;            // rollout step of the global plan (s)
  // CLF matrix P = [[p1, 0, p2], [0, p3, p4], [p2, p4, p5]] (eq. 15), must be positive definite.
  double p1 = 1.0, p2 = 0.0, p3 = 1.0, p4 = 0.0, p5 = 1.0;
  // The class-K function of the CLF condition: "linear" K(V) = clf_rate V, or "sqrt"
  // K(V) = clf_rate sqrt(V), which asks for a distance decrease at a constant rate and keeps the QP's
  // heading gain well scaled far from the target (a linear K makes it grow with V: bang-bang omega).
  std::string clf_class_k = "sqrt";
  double clf_rate = 1.0;       // linear: 1/s; sqrt: m/s (sqrt(V) is about the distance to the target)
  double cbf_rate = 1.0;       // alpha(h) = cbf_rate * h (1/s)
  double h_v = 1.0, h_omega = 0.2;   // H = diag(h_v, h_omega): control effort weights
  double q_v = 0.5, q_omega = 0.5;   // Q = diag(q_v, q_omega): smoothness weights against u_l
  // A small preferred turn rate: in a symmetric approach (an obstacle dead ahead of a target behind
  // it) the QP has no reason to pick a side, and float noise would pick one; the bias makes it
  // deterministic and the same in the plan and in the driven run ("keep right" when negative).
  double turn_bias = -0.02;    // (rad/s)
  double relax_weight = 50.0;  // p: weight of the CLF relaxation delta^2
  // Heading error reference: "bearing" (the direction to the target, whose dependence on x, y enters
  // L_g V) or "fixed" (the paper's literal e with a fixed theta_t; deadlocks behind obstacles).
  std::string heading_reference = "bearing";
  // Where the CBFs are evaluated: "center" (the paper's literal h_i: constrains v only, deadlocks in
  // front of obstacles), "lookahead" (a point `lookahead` ahead of the centre, so omega enters L_g h),
  // or "both" (centre and look-ahead point; deadlocks too: kept for the study).
  std::string barrier_point = "lookahead";
  double lookahead = 0.15;     // (m)
  // Grow the look-ahead point's circles (and wall margins) by `lookahead`: then |p - o| >= r_i + l
  // implies |c - o| >= r_i, so the paper's h_i at the centre stays >= 0 (forward invariance kept).
  bool lookahead_inflate = true;
  bool walls = true;           // keep the room walls out with half-plane CBFs
  double obstacle_range = 2.0; // SRP circles whose boundary is within this of the car enter the QP (m)
  std::string solver = "active_set";  // active_set | ipopt
  // Sub-goals: "grid" steers the CLF toward a point `guide_lookahead` ahead on an A* route around the
  // circles (grown by the look-ahead inflation plus `guide_margin`), which resolves deadlocks in front
  // of obstacle clusters; "none" aims the CLF straight at the target (the paper's).
  std::string guide = "grid";
  double guide_resolution = 0.1;  // route grid cell (m)
  // The route is searched on the geometry the barriers enforce: the SRP circles and the walls' r_s
  // margin grown by the look-ahead inflation. It prefers `guide_margin` more clearance than that and
  // accepts less (half, then none) only where no route keeps it; with none on the enforced geometry
  // itself (searched on cells half as large, so a gap the barrier passes is not lost between cell
  // centres) the goal has no path: the plan's status is no_path.
  double guide_margin = 0.1;      // preferred clearance of the route beyond the enforced circles (m)
  // ...but not at any price: the route with more clearance is taken only when it is at most this
  // many times as long as the shortest route of the three (in dense rooms the margin closes the
  // gaps the barrier passes, and the margin route goes round the whole cluster).
  double guide_max_detour = 1.05;
  double guide_lookahead = 1.0;   // distance of the sub-goal ahead along the route (m)
  // A stall: the route length left plus the turn still to make toward the sub-goal (at v_max /
  // omega_max metres per radian) has not shrunk by 2 cm for `guide_stall_time`. The controller then
  // blocks the narrowest place of the route just ahead (the gap it stalls in front of) and searches
  // the route again from where the car is, around that place (another homotopy class); 0: never.
  double guide_stall_time = 1.5;  // (s)
  double final_turn_gain = 1.5;  // in-place turn to a target heading: omega = gain * error (1/s)

  // Reads and validates [planner.cbf] (unknown keys are errors).
  static CbfOptions load(const Config& config);
};

}  // namespace lightnav::planning
