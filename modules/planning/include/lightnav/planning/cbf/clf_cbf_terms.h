#pragma once
// The CLF and CBF terms of the paper's QP for the unicycle s = (x, y, theta), u = (v, omega):
// f(s) = 0 (driftless), g(s) = [[cos theta, 0], [sin theta, 0], [0, 1]], so L_f = 0 and each term
// is its value and its L_g row (the coefficients of v and omega).
#include <optional>

#include "lightnav/common/geometry.h"
#include "lightnav/planning/cbf/cbf_options.h"
#include "lightnav/planning/problem.h"

namespace lightnav::planning {

// A scalar function of the state with its Lie derivative along g: d/dt value = lg_v v + lg_omega omega.
struct LieTerm {
  double value = 0;
  double lg_v = 0, lg_omega = 0;
};

// The CLF V = e P e' with e = (x - x_t, y - y_t, wrap(theta - theta_ref) + branch); theta_ref is the
// bearing to the goal (heading_reference = bearing) or the fixed `fixed_heading`. `branch` (0 or
// +-2 pi) picks which way round a heading error near +-pi is measured.
LieTerm evaluateClf(const CbfOptions& o, const Pose2& s, const Vec2& goal, std::optional<double> fixed_heading,
                    double branch = 0.0);

// The wrapped heading error wrap(theta - theta_ref) that evaluateClf uses (before the branch).
double clfHeadingError(const Pose2& s, const Vec2& goal, std::optional<double> fixed_heading);

// The point `offset` ahead of the car's centre along its heading.
Vec2 barrierPoint(const Pose2& s, double offset);

// h = |p - c|^2 - r^2 at the point `offset` ahead of the centre (offset 0: the paper's h_i).
LieTerm circleBarrier(const Circle& c, const Pose2& s, double offset);

// The four half-plane wall barriers h = distance of the point to a wall minus `margin`.
void wallBarriers(const RoomBounds& room, double margin, const Pose2& s, double offset, LieTerm out[4]);

}  // namespace lightnav::planning
