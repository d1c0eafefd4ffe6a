#include "lightnav/planning/cbf/clf_cbf_terms.h"

#include <cmath>

namespace lightnav::planning {

double clfHeadingError(const Pose2& s, const Vec2& goal, std::optional<double> fixed_heading) {
  const double dx = goal.x - s.x, dy = goal.y - s.y;
  if (fixed_heading) return wrapToPi(s.theta - *fixed_heading);
  return dx * dx + dy * dy > 1e-18 ? wrapToPi(s.theta - std::atan2(dy, dx)) : 0.0;
}

LieTerm evaluateClf(const CbfOptions& o, const Pose2& s, const Vec2& goal, std::optional<double> fixed_heading,
                    double branch) {
  const double dx = goal.x - s.x, dy = goal.y - s.y;
  const double rho2 = dx * dx + dy * dy;
  const bool bearing = !fixed_heading.has_value();
  const double e[3] = {s.x - goal.x, s.y - goal.y, clfHeadingError(s, goal, fixed_heading) + branch};
  // P e with P = [[p1, 0, p2], [0, p3, p4], [p2, p4, p5]].
  const double Pe[3] = {o.p1 * e[0] + o.p2 * e[2], o.p3 * e[1] + o.p4 * e[2],
                        o.p2 * e[0] + o.p4 * e[1] + o.p5 * e[2]};
  LieTerm t;
  t.value = e[0] * Pe[0] + e[1] * Pe[1] + e[2] * Pe[2];
  // grad_s V = J' (2 P e), J = de/ds; with a bearing reference e_theta depends on x and y too:
  // d(bearing)/dx = dy / rho^2, d(bearing)/dy = -dx / rho^2.
  double gx = 2 * Pe[0], gy = 2 * Pe[1];
  const double gth = 2 * Pe[2];
  if (bearing && rho2 > 1e-18) {
    gx += gth * (-dy / rho2);
    gy += gth * (dx / rho2);
  }
  t.lg_v = gx * std::cos(s.theta) + gy * std::sin(s.theta);
  t.lg_omega = gth;
  return t;
}

Vec2 barrierPoint(const Pose2& s, double offset) {
  return {s.x + offset * std::cos(s.theta), s.y + offset * std::sin(s.theta)};
}

LieTerm circleBarrier(const Circle& c, const Pose2& s, double offset) {
  const Vec2 d = barrierPoint(s, offset) - c.center;
  const double ct = std::cos(s.theta), st = std::sin(s.theta);
  LieTerm t;
  t.value = d.dot(d) - c.radius * c.radius;
  t.lg_v = 2 * (d.x * ct + d.y * st);
  t.lg_omega = 2 * offset * (-d.x * st + d.y * ct);
  return t;
}

void wallBarriers(const RoomBounds& room, double margin, const Pose2& s, double offset, LieTerm out[4]) {
  const Vec2 p = barrierPoint(s, offset);
  const double ct = std::cos(s.theta), st = std::sin(s.theta);
  // d p / dt = v (ct, st) + omega offset (-st, ct)
  out[0] = {p.x - (room.min_x + margin), ct, -offset * st};
  out[1] = {(room.max_x - margin) - p.x, -ct, offset * st};
  out[2] = {p.y - (room.min_y + margin), st, offset * ct};
  out[3] = {(room.max_y - margin) - p.y, -st, -offset * ct};
}

}  // namespace lightnav::planning
