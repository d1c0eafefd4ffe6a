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
    if (auto route = searchRoute(problem.start.position(), {})) {
      carrot_ = RouteCarrot(std::move(*route));
      // The first sub-goal, so that distanceToGo counts the turn toward it from the start on.
      RouteCarrot probe = carrot_;
      aim_ = probe.carrot(problem.start.position(), o_.guide_lookahead);
      has_aim_ = true;
    } else
      no_path_ = true;
  }
  if (o_.heading_reference == "fixed") {
    // The paper's literal e: a fixed target heading (the target's, else the start's bearing to it).
    const Vec2 d = problem.goal - problem.start.position();
    fixed_heading_ = problem.goal_yaw ? *problem.goal_yaw : std::atan2(d.y, d.x);
  }
}

namespace {

// How much the barriers grow the SRP circles and the walls' r_s margin: the look-ahead point's
// inflation (0 when only the centre is constrained).
double barrierInflation(const CbfOptions& o) {
  return o.barrier_point != "center" && o.lookahead_inflate ? o.lookahead : 0.0;
}

}  // namespace

std::optional<std::vector<Vec2>> ClfCbfController::searchRoute(const Vec2& from, const std::vector<Circle>& blocked) const {
  const double inflate = barrierInflation(o_);
  GridRouteRequest req;
  req.start = from;
  req.goal = problem_.goal;
  req.room = problem_.room;
  req.free_radius = inflate;
  const double margins[3] = {o_.guide_margin, 0.5 * o_.guide_margin, 0.0};
  const auto search = [&](double margin, double resolution) {
    const double grow = inflate + margin;
    req.circles.clear();
    for (Circle c : index_.circles()) {
      c.radius += grow;
      req.circles.push_back(c);
    }
    req.circles.insert(req.circles.end(), blocked.begin(), blocked.end());
    req.wall_margin = problem_.vehicle.safe_radius + grow;
    req.resolution = resolution;
    return gridRoute(req);
  };
  // Every margin's route on guide_resolution cells: the widest is taken unless it detours by more
  // than guide_max_detour times the shortest of them (then the next narrower one, and so on). No
  // route is shorter than the straight line: a route within the detour of that needs no narrower
  // search.
  const double straight = (problem_.goal - from).norm();
  std::optional<std::vector<Vec2>> routes[3];
  double lengths[3] = {INFINITY, INFINITY, INFINITY}, shortest = INFINITY;
  for (int k = 0; k < 3; ++k) {
    if (k > 0 && !(margins[k] < margins[k - 1])) continue;  // guide_margin = 0: one search
    routes[k] = search(margins[k], o_.guide_resolution);
    if (!routes[k]) continue;
    lengths[k] = polylineLength(*routes[k]);
    shortest = std::min(shortest, lengths[k]);
    if (lengths[k] <= o_.guide_max_detour * straight) break;
  }
  for (int k = 0; k < 3; ++k)
    if (routes[k] && lengths[k] <= o_.guide_max_detour * shortest) return routes[k];
  // None: on the enforced geometry itself a gap the barrier passes may be narrower than a cell, so
  // the last search is on cells half as large.
  return search(0.0, 0.5 * o_.guide_resolution);
}

bool ClfCbfController::rerouteAround(const Pose2& pose) {
  // The narrowest place of the route ahead: the sample (every 5 cm, as far as the sub-goal and half
  // a metre beyond) closest to the enforced circles, the walls' margin or an earlier block.
  const double inflate = barrierInflation(o_);
  const RoomBounds& room = problem_.room;
  const double wall = problem_.vehicle.safe_radius + inflate;
  auto clearance = [&](const Vec2& q) {
    double c = std::min({q.x - (room.min_x + wall), (room.max_x - wall) - q.x, q.y - (room.min_y + wall), (room.max_y - wall) - q.y});
    for (const Circle& k : index_.circles()) c = std::min(c, (q - k.center).norm() - (k.radius + inflate));
    for (const Circle& k : blocked_) c = std::min(c, (q - k.center).norm() - k.radius);
    return c;
  };
  RouteCarrot probe = carrot_;
  const Vec2 car = pose.position();
  Vec2 narrowest = car;
  double narrowestClearance = INFINITY;
  for (double ahead = 0.05; ahead <= o_.guide_lookahead + 0.5; ahead += 0.05) {
    const Vec2 q = probe.carrot(car, ahead);
    const double c = clearance(q);
    if (c < narrowestClearance) {
      narrowestClearance = c;
      narrowest = q;
    }
  }
  // A disc that closes the gap there on every grid the route is searched on.
  const Circle block{narrowest, std::max(0.0, narrowestClearance) + o_.guide_resolution};
  std::vector<Circle> blocked = blocked_;
  blocked.push_back(block);
  auto route = searchRoute(car, blocked);
  if (!route) {
    // Earlier blocks may have closed the only other way: try with this one alone.
    blocked = {block};
    route = searchRoute(car, blocked);
  }
  if (!route) return false;
  const double before = *distanceToGo(pose);
  blocked_ = std::move(blocked);
  carrot_ = RouteCarrot(std::move(*route));
  aim_ = carrot_.carrot(car, o_.guide_lookahead);
  branch_ = 0.0;
  progress_offset_ += before - *distanceToGo(pose);
  ++reroutes_;
  return true;
}

double ClfCbfController::turnToGo(const Pose2& pose, double branch) const {
  if (!has_aim_) return 0.0;
  const Vec2 d = aim_ - pose.position();
  if (d.dot(d) < 1e-18) return 0.0;
  const double e = wrapToPi(pose.theta - std::atan2(d.y, d.x));
  // Committed to a way round (branch +2 pi: clockwise, -2 pi: counter-clockwise), the turn left that
  // way, in [0, 2 pi): continuous where the wrapped error jumps from -pi to pi.
  double turn = std::abs(e);
  if (branch != 0.0) {
    turn = std::fmod(branch > 0 ? e : -e, 2 * kPi);
    if (turn < 0) turn += 2 * kPi;
  }
  return turn * problem_.vehicle.v_max / problem_.vehicle.omega_max;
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
  return carrot_.remaining(pose.position()) + turnToGo(pose, branch_) + progress_offset_;
}

QpSolution ClfCbfController::solveAt(const Pose2& s, const Vec2& aim, const ControlInput& in, double branch) {
  const LieTerm clf = evaluateClf(o_, s, aim, fixed_heading_, branch);
  return solver_->solve(buildClfCbfQp(o_, clf, barriers_, problem_.vehicle, in.last_v, in.last_omega));
}

ControlOutput ClfCbfController::compute(const ControlInput& in) {
  ControlOutput out;
  const VehicleLimits& lim = problem_.vehicle;
  if (const auto hold = atGoalControl(problem_, in, o_.final_turn_gain)) return *hold;
  if (!carrot_.empty() && o_.guide_stall_time > 0) {
    // Stall watch: no progress (route left plus turn to make) for guide_stall_time re-routes.
    const double d = *distanceToGo(in.pose);
    if (!stall_started_ || d < stall_best_ - 0.02) {
      stall_best_ = d;
      stall_since_ = in.t;
      stall_started_ = true;
    } else if (in.t - stall_since_ > o_.guide_stall_time) {
      rerouteAround(in.pose);
      stall_started_ = false;
    }
  }
  collectBarriers(in.pose);
  const Vec2 aim = carrot_.empty() ? problem_.goal : carrot_.carrot(in.pose.position(), o_.guide_lookahead);
  aim_ = aim;
  has_aim_ = true;
  const double e = clfHeadingError(in.pose, aim, fixed_heading_);
  const double branchBefore = branch_;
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
  // The turn still to make is measured the way round the car now turns: distanceToGo runs on
  // continuously when that way changes.
  if (branch_ != branchBefore) progress_offset_ += turnToGo(in.pose, branchBefore) - turnToGo(in.pose, branch_);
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
