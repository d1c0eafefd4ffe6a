#include "lightnav/local/teb_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "ipopt_band_solver.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/local/teb_nlp.h"

namespace lightnav::local {
namespace {

// The car is at the band's end when closer than this (m): nothing left to plan, the command is a stop.
constexpr double kArrived = 1e-3;
// Step of the search for an obstacle-free band end along the reference (m).
constexpr double kEndSearchStep = 0.05;
// Extra distance an initial pose is pushed beyond an obstacle's clearance, so Ipopt starts feasible
// with respect to it (m).
constexpr double kDeflectMargin = 0.05;
// Rounds of "solve, add the (pose, obstacle) pairs the band came too close to, solve again".
constexpr int kPairRounds = 3;

void requireFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw Error("local problem: " + what + " is not finite");
}

void validate(const LocalProblem& p) {
  requireFinite(p.start.x, "start x");
  requireFinite(p.start.y, "start y");
  requireFinite(p.start.theta, "start theta");
  requireFinite(p.v, "v");
  requireFinite(p.omega, "omega");
  requireFinite(p.clearance, "clearance");
  if (p.clearance < 0) throw Error("local problem: clearance " + formatNumber(p.clearance) + " is negative");
  if (p.reference.empty()) throw Error("local problem: the reference is empty");
  for (std::size_t i = 0; i < p.reference.size(); ++i) {
    requireFinite(p.reference[i].x, "reference pose " + std::to_string(i) + " x");
    requireFinite(p.reference[i].y, "reference pose " + std::to_string(i) + " y");
    requireFinite(p.reference[i].theta, "reference pose " + std::to_string(i) + " theta");
  }
  for (std::size_t j = 0; j < p.obstacles.size(); ++j) {
    const auto& o = p.obstacles[j];
    const std::string name = "obstacle " + std::to_string(j);
    requireFinite(o.center.x, name + " center x");
    requireFinite(o.center.y, name + " center y");
    requireFinite(o.radius, name + " radius");
    requireFinite(o.velocity.x, name + " velocity x");
    requireFinite(o.velocity.y, name + " velocity y");
    if (o.radius < 0) throw Error("local problem: " + name + " radius " + formatNumber(o.radius) + " is negative");
  }
  requireFinite(p.vehicle.v_max, "vehicle v_max");
  requireFinite(p.vehicle.omega_max, "vehicle omega_max");
  if (!(p.vehicle.v_max > 0)) throw Error("local problem: vehicle v_max must be > 0");
  if (!(p.vehicle.omega_max > 0)) throw Error("local problem: vehicle omega_max must be > 0");
}

Vec2 predicted(const LocalObstacle& o, double t) { return o.center + o.velocity * t; }

// Times t_i at which the band reaches each pose.
std::vector<double> poseTimes(const TebBand& band) {
  std::vector<double> t{0.0};
  for (double d : band.dt) t.push_back(t.back() + d);
  return t;
}

bool clearOfStatic(const Vec2& p, const LocalProblem& problem, double margin) {
  for (const auto& o : problem.obstacles)
    if (o.velocity.x == 0 && o.velocity.y == 0 && (p - o.center).norm() < o.radius + problem.clearance + margin)
      return false;
  return true;
}

// The reference window the band follows: max_global_plan_lookahead_dist long, lengthened (or, failing
// that, shortened) until its end is clear of the static obstacles. Empty if no such end exists.
std::vector<Vec2> bandWindow(const LocalProblem& problem, double lookahead) {
  const std::vector<Vec2> full = referenceWindow(problem.reference, problem.start.position(), 1e18);
  const double length = polylineLength(full);
  const double wanted = std::min(lookahead, length);
  auto free = [&](double s) { return clearOfStatic(pointAlong(full, s), problem, kDeflectMargin); };
  double chosen = -1;
  for (double s = wanted; s <= length + 1e-12 && chosen < 0; s = std::min(s + kEndSearchStep, length + 1.0))
    if (free(std::min(s, length))) chosen = std::min(s, length);
  for (double s = wanted - kEndSearchStep; s > 0 && chosen < 0; s -= kEndSearchStep)
    if (free(s)) chosen = s;
  if (chosen < 0) return {};
  return referenceWindow(problem.reference, problem.start.position(), chosen);
}

// Pushes inner poses that start inside an obstacle's clearance (at their initial times) out to it:
// Ipopt's distance constraint has no useful gradient at the obstacle's centre. A pose on the centre
// goes to the right of the band's direction (deterministic, as the global planner's "keep right").
void deflect(TebBand& band, const LocalProblem& problem) {
  const std::vector<double> t = poseTimes(band);
  for (std::size_t i = 1; i + 1 < band.poses.size(); ++i) {
    for (const auto& o : problem.obstacles) {
      const Vec2 c = predicted(o, t[i]);
      const double need = o.radius + problem.clearance + kDeflectMargin;
      Vec2 away = band.poses[i].position() - c;
      const double d = away.norm();
      if (d >= need) continue;
      if (d < 1e-9) {
        const Vec2 dir = band.poses[i + 1].position() - band.poses[i - 1].position();
        away = {dir.y, -dir.x};
        if (away.norm() < 1e-12) away = {std::sin(band.poses[i].theta), -std::cos(band.poses[i].theta)};
      }
      const Vec2 p = c + away * (need / away.norm());
      band.poses[i].x = p.x;
      band.poses[i].y = p.y;
    }
  }
}

// (pose, obstacle) pairs whose distance at the band's times is within obstacle_range.
std::vector<std::pair<int, int>> nearPairs(const TebBand& band, const LocalProblem& problem, double range) {
  std::vector<std::pair<int, int>> pairs;
  const std::vector<double> t = poseTimes(band);
  for (std::size_t i = 1; i < band.poses.size(); ++i)
    for (std::size_t j = 0; j < problem.obstacles.size(); ++j) {
      const auto& o = problem.obstacles[j];
      if ((band.poses[i].position() - predicted(o, t[i])).norm() - o.radius <= range) pairs.push_back({int(i), int(j)});
    }
  return pairs;
}

// Pairs not yet constrained that the band violates (by more than tol).
std::vector<std::pair<int, int>> violatedPairs(const TebBand& band, const LocalProblem& problem,
                                               const std::vector<std::pair<int, int>>& have, double tol) {
  std::vector<std::pair<int, int>> out;
  const std::vector<double> t = poseTimes(band);
  for (std::size_t i = 1; i < band.poses.size(); ++i)
    for (std::size_t j = 0; j < problem.obstacles.size(); ++j) {
      const auto& o = problem.obstacles[j];
      if ((band.poses[i].position() - predicted(o, t[i])).norm() >= o.radius + problem.clearance - tol) continue;
      const std::pair<int, int> pr{int(i), int(j)};
      if (std::find(have.begin(), have.end(), pr) == have.end()) out.push_back(pr);
    }
  return out;
}

const char* kindName(TebNlp::Kind k) {
  switch (k) {
    case TebNlp::Kind::Kinematics: return "kinematics";
    case TebNlp::Kind::Forward: return "forward driving";
    case TebNlp::Kind::Separation: return "pose separation";
    case TebNlp::Kind::Velocity: return "velocity limit";
    case TebNlp::Kind::AngularVelocity: return "angular velocity limit";
    case TebNlp::Kind::AccelerationStart: return "acceleration from the start speed";
    case TebNlp::Kind::Acceleration: return "acceleration limit";
    case TebNlp::Kind::AccelerationEnd: return "deceleration to rest";
    case TebNlp::Kind::AngularAccelerationStart: return "angular acceleration from the start speed";
    case TebNlp::Kind::AngularAcceleration: return "angular acceleration limit";
    case TebNlp::Kind::AngularAccelerationEnd: return "angular deceleration to rest";
    case TebNlp::Kind::Obstacle: return "obstacle distance";
  }
  return "constraint";
}

}  // namespace

struct TebPlanner::Impl {
  explicit Impl(const TebOptions& o) : options(o), solver(o) {}
  TebOptions options;
  IpoptBandSolver solver;
  TebBand warm;  // the last Ok band, empty when there is none

  // The starting band of this cycle, and whether it is a warm one.
  TebBand startingBand(const LocalProblem& problem, const std::vector<Vec2>& window, double vStart,
                       bool endAtRest, bool& isWarm) const {
    const Vec2 end = window.back();
    TebBand band = warm;
    isWarm = options.warm_start && !band.empty() && pruneBand(band, problem.start, options.reinit_distance) &&
             (band.poses.back().position() - end).norm() <= options.reinit_distance;
    if (!isWarm)
      return initialBand(problem.start, window, vStart, problem.vehicle.v_max, endAtRest, options);
    Pose2& last = band.poses.back();
    last.x = end.x;
    last.y = end.y;
    const double gap = (end - band.poses[band.poses.size() - 2].position()).norm();
    band.dt.back() = std::max(band.dt.back(), gap / problem.vehicle.v_max);
    return band;
  }
};

TebPlanner::TebPlanner(const TebOptions& options) : impl_(std::make_unique<Impl>(options)) {}
TebPlanner::~TebPlanner() = default;
TebPlanner::TebPlanner(TebPlanner&&) noexcept = default;
TebPlanner& TebPlanner::operator=(TebPlanner&&) noexcept = default;

void TebPlanner::reset() { impl_->warm = TebBand{}; }
const TebOptions& TebPlanner::options() const { return impl_->options; }

LocalPlan TebPlanner::plan(const LocalProblem& problem) {
  validate(problem);
  const auto t0 = std::chrono::steady_clock::now();
  const TebOptions& o = impl_->options;
  LocalPlan out;
  auto finish = [&](LocalStatus st, std::string message) {
    out.status = st;
    out.message = std::move(message);
    if (st != LocalStatus::Ok) {
      out.v = out.omega = 0;
      impl_->warm = TebBand{};
    }
    out.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };

  const double vStart = std::clamp(problem.v, 0.0, problem.vehicle.v_max);
  const double omegaStart = std::clamp(problem.omega, -problem.vehicle.omega_max, problem.vehicle.omega_max);
  const std::vector<Vec2> window = bandWindow(problem, o.max_global_plan_lookahead_dist);
  if (window.empty()) {
    out.poses = {problem.start};
    return finish(LocalStatus::Infeasible, "no point of the reference ahead is clear of the obstacles");
  }
  const Vec2 last = problem.reference.back().position();
  const bool endAtRest = problem.reference_ends_at_goal && (window.back() - last).norm() < 1e-6;
  if ((window.back() - problem.start.position()).norm() < kArrived) {
    out.poses = {problem.start};
    return finish(LocalStatus::Ok, "at the end of the reference");
  }

  bool isWarm = false;
  TebBand band = impl_->startingBand(problem, window, vStart, endAtRest, isWarm);
  resizeBand(band, o);
  deflect(band, problem);

  TebNlpSetup setup;
  setup.options = o;
  setup.v_max = problem.vehicle.v_max;
  setup.omega_max = problem.vehicle.omega_max;
  setup.v_start = vStart;
  setup.omega_start = omegaStart;
  setup.end_at_rest = endAtRest;
  setup.clearance = problem.clearance;
  setup.obstacles = problem.obstacles;
  setup.pairs = nearPairs(band, problem, o.obstacle_range);
  setup.reference = window;

  std::string why;
  for (int round = 0; round < kPairRounds; ++round) {
    const TebNlp nlp(setup, band);
    const BandSolve solve = impl_->solver.solve(nlp, nlp.initialPoint(), isWarm || round > 0);
    out.iterations += solve.iterations;
    if (solve.x.size() != std::size_t(nlp.variables()))
      return finish(LocalStatus::Failed, "Ipopt failed: " + solve.status);
    band = nlp.band(solve.x.data());
    std::vector<double> g(std::size_t(nlp.constraints()));
    nlp.constraintValues(solve.x.data(), g.data());
    int worst = -1;
    const double violation = nlp.maxViolation(g.data(), &worst);
    if (violation > o.solver_tolerance) {
      why = std::string(kindName(nlp.kind(worst))) + " violated by " + formatNumber(violation) + " (Ipopt: " +
            solve.status + ")";
      out.poses = band.poses;
      out.dt = band.dt;
      return finish(solve.infeasible || solve.converged ? LocalStatus::Infeasible : LocalStatus::Failed,
                    "no feasible band: " + why);
    }
    const auto missed = violatedPairs(band, problem, setup.pairs, o.solver_tolerance);
    if (missed.empty()) {
      out.poses = band.poses;
      out.dt = band.dt;
      const double dx = band.poses[1].x - band.poses[0].x, dy = band.poses[1].y - band.poses[0].y;
      out.v = std::clamp(std::hypot(dx, dy) / band.dt[0], 0.0, problem.vehicle.v_max);
      out.omega = std::clamp((band.poses[1].theta - band.poses[0].theta) / band.dt[0], -problem.vehicle.omega_max,
                             problem.vehicle.omega_max);
      impl_->warm = band;
      return finish(LocalStatus::Ok, "band of " + std::to_string(band.poses.size()) + " poses, " +
                                         formatNumber(band.duration()) + " s (Ipopt: " + solve.status + ")");
    }
    setup.pairs.insert(setup.pairs.end(), missed.begin(), missed.end());
  }
  out.poses = band.poses;
  out.dt = band.dt;
  return finish(LocalStatus::Infeasible, "the band kept meeting obstacles outside obstacle_range");
}

}  // namespace lightnav::local
