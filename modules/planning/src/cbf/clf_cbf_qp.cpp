#include "lightnav/planning/cbf/clf_cbf_qp.h"

#include <algorithm>
#include <cmath>

#include "lightnav/planning/qp/active_set_solver.h"
#include "lightnav/planning/qp/ipopt_solver.h"

namespace lightnav::planning {

QpProblem buildClfCbfQp(const CbfOptions& o, const LieTerm& clf, const std::vector<LieTerm>& barriers,
                        const VehicleLimits& limits, double last_v, double last_omega) {
  // z = (v, omega, delta); 1/2 u'Hu + p delta^2 + (u - u_l)'Q(u - u_l) = 1/2 z'Gz + c'z + const.
  QpProblem qp(3);
  qp.G[0] = o.h_v + 2 * o.q_v;
  qp.G[4] = o.h_omega + 2 * o.q_omega;
  qp.G[8] = 2 * o.relax_weight;
  qp.c = {-2 * o.q_v * last_v, -2 * o.q_omega * last_omega - qp.G[4] * o.turn_bias, 0.0};
  // CLF: L_g V u + K(V) <= delta
  const double K = o.clf_class_k == "sqrt" ? o.clf_rate * std::sqrt(std::max(clf.value, 0.0)) : o.clf_rate * clf.value;
  qp.addRow({clf.lg_v, clf.lg_omega, -1.0}, -K);
  // CBF: L_g h u + alpha(h) >= 0
  for (const auto& h : barriers) qp.addRow({-h.lg_v, -h.lg_omega, 0.0}, o.cbf_rate * h.value);
  qp.lower = {limits.v_min, -limits.omega_max, -QpProblem::kInf};
  qp.upper = {limits.v_max, limits.omega_max, QpProblem::kInf};
  return qp;
}

std::unique_ptr<QpSolver> makeQpSolver(const std::string& name) {
  if (name == "ipopt") return std::make_unique<IpoptQpSolver>();
  return std::make_unique<ActiveSetQpSolver>();
}

ClfCbfController::ClfCbfController(const CbfOptions& options, const PlanningProblem& problem)
    : o_(options), problem_(problem),
      index_(srpCircles(problem.obstacles, problem.vehicle.safe_radius), std::max(1.0, options.obstacle_range)),
      solver_(makeQpSolver(options.solver)) {
  if (o_.guide == "grid") {
    // The route keeps the clearance the look-ahead barrier needs, plus a margin, so it is drivable.
    const double grow = (o_.barrier_point != "center" && o_.lookahead_inflate ? o_.lookahead : 0.0) + o_.guide_margin;
    GridRouteRequest req;
    req.start = problem.start.position();
    req.goal = problem.goal;
    for (Circle c : index_.circles()) {
      c.radius += grow;
      req.circles.push_back(c);
    }
    req.room = problem.room;
    req.wall_margin = problem.vehicle.safe_radius + grow;
    req.resolution = o_.guide_resolution;
    if (auto route = gridRoute(req)) carrot_ = RouteCarrot(std::move(*route));
  }
  if (o_.heading_reference == "fixed") {
    // The paper's literal e: a fixed target heading (the target's, else the start's bearing to it).
    const Vec2 d = problem.goal - problem.start.position();
    fixed_heading_ = problem.goal_yaw ? *problem.goal_yaw : std::atan2(d.y, d.x);
  }
}

void ClfCbfController::collectBarriers(const Pose2& s) {
  barriers_.clear();
  std::vector<double> offsets;
  if (o_.barrier_point != "lookahead") offsets.push_back(0.0);
  if (o_.barrier_point != "center") offsets.push_back(o_.lookahead);
  index_.near(s.position(), o_.obstacle_range + o_.lookahead, near_);
  for (double off : offsets) {
    const double grow = (off > 0 && o_.lookahead_inflate) ? off : 0.0;
    for (int i : near_) {
      Circle c = index_.circles()[std::size_t(i)];
      c.radius += grow;
      barriers_.push_back(circleBarrier(c, s, off));
    }
    if (o_.walls) {
      LieTerm w[4];
      wallBarriers(problem_.room, problem_.vehicle.safe_radius + grow, s, off, w);
      for (const auto& t : w)
        if (t.value < o_.obstacle_range) barriers_.push_back(t);
    }
  }
}

std::optional<double> ClfCbfController::distanceToGo(const Pose2& pose) const {
  if (carrot_.empty()) return std::nullopt;
  return carrot_.remaining(pose.position());
}

QpSolution ClfCbfController::solveAt(const Pose2& s, const Vec2& aim, const ControlInput& in, double branch) {
  const LieTerm clf = evaluateClf(o_, s, aim, fixed_heading_, branch);
  return solver_->solve(buildClfCbfQp(o_, clf, barriers_, problem_.vehicle, in.last_v, in.last_omega));
}

ControlOutput ClfCbfController::compute(const ControlInput& in) {
  ControlOutput out;
  const VehicleLimits& lim = problem_.vehicle;
  if (const auto hold = atGoalControl(problem_, in.pose, o_.final_turn_gain)) return *hold;
  collectBarriers(in.pose);
  const Vec2 aim = carrot_.empty() ? problem_.goal : carrot_.carrot(in.pose.position(), o_.guide_lookahead);
  const double e = clfHeadingError(in.pose, aim, fixed_heading_);
  if (std::abs(e) < kPi / 2) branch_ = 0.0;  // facing the target again: the usual short way round
  QpSolution sol = solveAt(in.pose, aim, in, branch_);
  if (branch_ == 0.0 && std::abs(e) > 2 * kPi / 3 && sol.ok()) {
    // Facing away, a heading error near +-pi has two ways round. If a barrier blocks the short one
    // (the QP barely turns), take the other and keep it until the car faces the target.
    const double other = e > 0 ? -2 * kPi : 2 * kPi;
    const QpSolution alt = solveAt(in.pose, aim, in, other);
    if (alt.ok() && std::abs(alt.z[1]) > std::abs(sol.z[1]) + 0.1 * lim.omega_max) {
      sol = alt;
      branch_ = other;
    }
  }
  if (sol.ok() && std::isfinite(sol.z[0]) && std::isfinite(sol.z[1])) {
    out.v = std::clamp(sol.z[0], lim.v_min, lim.v_max);
    out.omega = std::clamp(sol.z[1], -lim.omega_max, lim.omega_max);
    return out;
  }
  // Safe fallback: stop, and turn so the most violated barrier grows (never NaN, never forward).
  out.fallback = true;
  const LieTerm* worst = nullptr;
  for (const auto& b : barriers_)
    if (!worst || b.value < worst->value) worst = &b;
  if (worst && std::abs(worst->lg_omega) > 1e-9) out.omega = worst->lg_omega > 0 ? lim.omega_max : -lim.omega_max;
  out.v = std::max(0.0, lim.v_min);
  return out;
}

}  // namespace lightnav::planning
