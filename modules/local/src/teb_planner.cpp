#include "lightnav/local/teb_planner.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <cmath>
#include <string>

#include "ipopt_band_solver.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/common/stopwatch.h"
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
// Poses this far or less inside an obstacle's clearance are left to Ipopt (m): a solved band rests on
// the clearance, and a pose inserted between two of its poses lies inside by up to the chord's depth.
constexpr double kDeflectDepth = 0.02;
// Half the arc length over which an initial detour around an obstacle bends the band (m).
constexpr double kDetourHalfLength = 1.0;
// The retry after a failed solve starts from a band this many times slower (crossing obstacles first).
constexpr double kLaterPace = 2.5;
// Rounds of "solve, add the (pose, obstacle) pairs the band came too close to, solve again".
constexpr int kPairRounds = 3;

void requireFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw Error("local problem: " + what + " is not finite");
}

void requireFinite(const Vec2& v, const std::string& what) {
  requireFinite(v.x, what + " x");
  requireFinite(v.y, what + " y");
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
    requireFinite(o.center, name + " center");
    requireFinite(o.radius, name + " radius");
    requireFinite(o.velocity, name + " velocity");
    requireFinite(o.growth, name + " growth");
    if (o.growth < 0) throw Error("local problem: " + name + " growth " + formatNumber(o.growth) + " is negative");
    if (o.radius < 0) throw Error("local problem: " + name + " radius " + formatNumber(o.radius) + " is negative");
  }
  for (std::size_t j = 0; j < p.walls.size(); ++j) {
    const LocalWall& w = p.walls[j];
    const std::string name = "wall " + std::to_string(j);
    requireFinite(w.normal, name + " normal");
    requireFinite(w.offset, name + " offset");
    if (std::abs(w.normal.norm() - 1) > 1e-6) throw Error("local problem: " + name + " normal is not a unit vector");
  }
  requireFinite(p.vehicle.v_max, "vehicle v_max");
  requireFinite(p.vehicle.omega_max, "vehicle omega_max");
  if (!(p.vehicle.v_max > 0)) throw Error("local problem: vehicle v_max must be > 0");
  if (!(p.vehicle.omega_max > 0)) throw Error("local problem: vehicle omega_max must be > 0");
}

double unwrapNear(double angle, double near) { return near + wrapToPi(angle - near); }

// Times t_i at which the band reaches each pose.
std::vector<double> poseTimes(const TebBand& band) {
  std::vector<double> t{0.0};
  for (double d : band.dt) t.push_back(t.back() + d);
  return t;
}

bool clearOfStatic(const Vec2& p, const LocalProblem& problem, double margin) {
  for (const auto& o : problem.obstacles)
    if (!o.changesWithTime() && (p - o.center).norm() < o.radius + problem.clearance + margin)
      return false;
  for (const LocalWall& w : problem.walls)
    if (w.distance(p) < problem.clearance + margin) return false;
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

// Bends the band around obstacles its poses start inside (at their initial times): Ipopt's distance
// constraint has no useful gradient at an obstacle's centre, and a band through an obstacle is far
// from feasible. The pose deepest inside is moved sideways, across the band, out to the clearance, its
// neighbours within kDetourHalfLength of arc by a cosine bump of the same shift, so the detour's
// curvature stays within what the turn-rate limits allow. An obstacle dead ahead is passed on the
// right (deterministic, as the global planner's "keep right"); `flip` passes every obstacle on its
// other side instead. Headings are then re-derived from the
// positions and intervals lengthened to keep within v_max. Returns true if it moved a pose.
bool deflect(TebBand& band, const LocalProblem& problem, bool flip) {
  bool moved = false;
  const std::size_t n = band.poses.size();
  for (const auto& o : problem.obstacles) {
    const std::vector<double> t = poseTimes(band);
    std::size_t deepest = 0;
    double depth = kDeflectDepth;
    for (std::size_t i = 1; i + 1 < n; ++i) {
      // Only poses that violate the clearance itself count: a solved band rests right on it.
      const double d = o.radiusAt(t[i]) + problem.clearance - (band.poses[i].position() - o.centerAt(t[i])).norm();
      if (d > depth) {
        depth = d;
        deepest = i;
      }
    }
    if (deepest == 0) continue;
    auto normalAt = [&](std::size_t i) {
      Vec2 dir = band.poses[i + 1].position() - band.poses[i - 1].position();
      if (dir.norm() < 1e-12) dir = {std::cos(band.poses[i].theta), std::sin(band.poses[i].theta)};
      dir = dir * (1.0 / dir.norm());
      return Vec2{-dir.y, dir.x};
    };
    const Vec2 rel = band.poses[deepest].position() - o.centerAt(t[deepest]);
    const double across = rel.dot(normalAt(deepest));
    const double side = (across > 1e-9 ? 1.0 : -1.0) * (flip ? -1.0 : 1.0);
    const double along = std::sqrt(std::max(0.0, rel.dot(rel) - across * across));
    const double need = o.radiusAt(t[deepest]) + problem.clearance + kDeflectMargin;
    const double shift = side * std::sqrt(std::max(0.0, need * need - along * along)) - across;
    std::vector<double> arc(n, 0.0);
    for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + (band.poses[i].position() - band.poses[i - 1].position()).norm();
    std::vector<Vec2> normals(n);
    for (std::size_t i = 1; i + 1 < n; ++i) normals[i] = normalAt(i);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double u = (arc[i] - arc[deepest]) / kDetourHalfLength;
      if (std::abs(u) >= 1) continue;
      const Vec2 p = band.poses[i].position() + normals[i] * (shift * 0.5 * (1 + std::cos(kPi * u)));
      band.poses[i].x = p.x;
      band.poses[i].y = p.y;
    }
    moved = true;
  }
  if (!moved) return false;
  for (std::size_t i = 1; i + 1 < band.poses.size(); ++i) {
    const Vec2 d = band.poses[i + 1].position() - band.poses[i - 1].position();
    if (d.norm() > 1e-9) band.poses[i].theta = unwrapNear(std::atan2(d.y, d.x), band.poses[i - 1].theta);
  }
  for (std::size_t k = 0; k < band.dt.size(); ++k) {
    const double len = (band.poses[k + 1].position() - band.poses[k].position()).norm();
    band.dt[k] = std::max(band.dt[k], len / problem.vehicle.v_max);
  }
  return true;
}

// (pose, obstacle) pairs whose gap (distance at the band's predicted times minus the obstacle's
// radius) is below `gap`.
std::vector<std::pair<int, int>> pairsCloserThan(const TebBand& band, const LocalProblem& problem, double gap) {
  std::vector<std::pair<int, int>> pairs;
  const std::vector<double> t = poseTimes(band);
  for (std::size_t i = 1; i < band.poses.size(); ++i)
    for (std::size_t j = 0; j < problem.obstacles.size(); ++j) {
      const auto& o = problem.obstacles[j];
      if ((band.poses[i].position() - o.centerAt(t[i])).norm() - o.radiusAt(t[i]) < gap) pairs.push_back({int(i), int(j)});
    }
  return pairs;
}

// (pose, wall) pairs whose distance from the face is below `gap`.
std::vector<std::pair<int, int>> wallPairsCloserThan(const TebBand& band, const LocalProblem& problem, double gap) {
  std::vector<std::pair<int, int>> pairs;
  for (std::size_t i = 1; i < band.poses.size(); ++i)
    for (std::size_t j = 0; j < problem.walls.size(); ++j)
      if (problem.walls[j].distance(band.poses[i].position()) < gap) pairs.push_back({int(i), int(j)});
  return pairs;
}

// Of `closer` (pairs the band comes too close to), those not in `have`.
std::vector<std::pair<int, int>> missingPairs(const std::vector<std::pair<int, int>>& closer,
                                              const std::vector<std::pair<int, int>>& have) {
  std::vector<std::pair<int, int>> out;
  for (const auto& pr : closer)
    if (std::find(have.begin(), have.end(), pr) == have.end()) out.push_back(pr);
  return out;
}

const char* kindName(TebNlp::Kind k) {
  switch (k) {
    case TebNlp::Kind::Kinematics: return "kinematics";
    case TebNlp::Kind::Forward: return "forward driving";
    case TebNlp::Kind::Separation: return "pose separation";
    case TebNlp::Kind::Velocity: return "velocity limit";
    case TebNlp::Kind::AngularVelocity: return "angular velocity limit";
    case TebNlp::Kind::Time: return "arrival times";
    case TebNlp::Kind::AccelerationStart: return "acceleration from the start speed";
    case TebNlp::Kind::Acceleration: return "acceleration limit";
    case TebNlp::Kind::AccelerationEnd: return "deceleration to rest";
    case TebNlp::Kind::AngularAccelerationStart: return "angular acceleration from the start speed";
    case TebNlp::Kind::AngularAcceleration: return "angular acceleration limit";
    case TebNlp::Kind::AngularAccelerationEnd: return "angular deceleration to rest";
    case TebNlp::Kind::Obstacle: return "obstacle distance";
    case TebNlp::Kind::Wall: return "wall distance";
  }
  return "constraint";
}

}  // namespace

// The last Ok solve, to warm-start the next cycle from.
struct WarmStart {
  TebBand band;
  std::vector<TebNlp::RowKey> rows;  // its program's rows ...
  Multipliers multipliers;           // ... and Ipopt's multipliers at the solution
  int poses = 0;                     // its program's band size
};

// The previous solve's multipliers moved onto `nlp`, whose pose i was pose origin[i] of the previous
// band (-1: new). Rows and variables are matched by kind and pose index; unmatched ones start at 0.
// After resizing, a row's neighbours may have changed: the carried values are a starting guess only.
Multipliers carryMultipliers(const WarmStart& w, const TebNlp& nlp, const std::vector<int>& origin) {
  std::map<TebNlp::RowKey, double> previous;
  for (std::size_t r = 0; r < w.rows.size(); ++r) previous[w.rows[r]] = w.multipliers.lambda[r];
  Multipliers m;
  m.lambda.assign(std::size_t(nlp.constraints()), 0.0);
  for (int r = 0; r < nlp.constraints(); ++r) {
    TebNlp::RowKey key = nlp.rowKey(r);
    key.k = origin[std::size_t(key.k)];
    if (key.k < 0) continue;
    const auto it = previous.find(key);
    if (it != previous.end()) m.lambda[std::size_t(r)] = it->second;
  }
  m.zL.assign(std::size_t(nlp.variables()), 0.0);
  m.zU = m.zL;
  for (int v = 0; v < nlp.variables(); ++v) {
    const int old = nlp.previousVariable(v, origin, w.poses);
    if (old < 0) continue;
    m.zL[std::size_t(v)] = w.multipliers.zL[std::size_t(old)];
    m.zU[std::size_t(v)] = w.multipliers.zU[std::size_t(old)];
  }
  return m;
}

// The outcome of optimising one starting band.
struct Attempt {
  LocalStatus status = LocalStatus::Failed;
  std::string message;
  TebBand band;
  int iterations = 0;
};

struct TebPlanner::Impl {
  explicit Impl(const TebOptions& o) : options(o), solver(o) {}
  TebOptions options;
  IpoptBandSolver solver;
  WarmStart warm;  // band empty when there is none

  // Optimises `band` under the constraints of `setup` plus the (pose, obstacle or wall) pairs within
  // obstacle_range, adding pairs it comes too close to and solving again (kPairRounds at most). On
  // success the band becomes the next cycle's warm start. `origin` (optional): carry the previous
  // multipliers, pose i having been pose origin[i] of the warm band. `warm`: a near-optimal start.
  Attempt optimise(const LocalProblem& problem, TebNlpSetup setup, TebBand band, const std::vector<int>* origin,
                   bool isWarm) {
    Attempt a;
    setup.pairs = pairsCloserThan(band, problem, options.obstacle_range);
    setup.wall_pairs = wallPairsCloserThan(band, problem, options.obstacle_range);
    for (int round = 0; round < kPairRounds; ++round) {
      const TebNlp nlp(setup, band);
      const bool carry = origin && round == 0;
      const Multipliers carried = carry ? carryMultipliers(warm, nlp, *origin) : Multipliers{};
      const BandSolve solve = solver.solve(nlp, nlp.initialPoint(), isWarm || round > 0, carry ? &carried : nullptr);
      a.iterations += solve.iterations;
      if (solve.x.size() != std::size_t(nlp.variables())) {
        a.message = "Ipopt failed: " + solve.status;
        return a;
      }
      a.band = nlp.band(solve.x.data());
      std::vector<double> g(std::size_t(nlp.constraints()));
      nlp.constraintValues(solve.x.data(), g.data());
      int worst = -1;
      const double violation = nlp.maxViolation(g.data(), &worst);
      if (violation > options.solver_tolerance) {
        a.status = solve.infeasible || solve.converged ? LocalStatus::Infeasible : LocalStatus::Failed;
        a.message = "no feasible band: " + std::string(kindName(nlp.kind(worst))) + " violated by " +
                    formatNumber(violation) + " (Ipopt: " + solve.status + ")";
        return a;
      }
      const double tooClose = problem.clearance - options.solver_tolerance;
      const auto missed = missingPairs(pairsCloserThan(a.band, problem, tooClose), setup.pairs);
      const auto missedWalls = missingPairs(wallPairsCloserThan(a.band, problem, tooClose), setup.wall_pairs);
      if (missed.empty() && missedWalls.empty()) {
        a.status = LocalStatus::Ok;
        a.message = "band of " + std::to_string(a.band.poses.size()) + " poses, " + formatNumber(a.band.duration()) +
                    " s (Ipopt: " + solve.status + ")";
        warm.band = a.band;
        warm.multipliers = solve.multipliers;
        warm.poses = nlp.poses();
        warm.rows.clear();
        for (int r = 0; r < nlp.constraints(); ++r) warm.rows.push_back(nlp.rowKey(r));
        return a;
      }
      setup.pairs.insert(setup.pairs.end(), missed.begin(), missed.end());
      setup.wall_pairs.insert(setup.wall_pairs.end(), missedWalls.begin(), missedWalls.end());
    }
    a.status = LocalStatus::Infeasible;
    a.message = "the band kept meeting obstacles or walls outside obstacle_range";
    return a;
  }

  // The starting band of this cycle; `shift` gets the number of poses pruned from the warm band, or
  // -1 for a fresh band.
  TebBand startingBand(const LocalProblem& problem, const std::vector<Vec2>& window, double vStart,
                       bool endAtRest, int& shift) const {
    const Vec2 end = window.back();
    TebBand band = warm.band;
    shift = options.warm_start && !band.empty() ? pruneBand(band, problem.start, options.reinit_distance) : -1;
    if (shift >= 0 && (band.poses.back().position() - end).norm() > options.reinit_distance) shift = -1;
    if (shift < 0)
      return initialBand(problem.start, window, vStart, problem.vehicle.v_max, endAtRest, options);
    // The end moves with the look-ahead point; the last interval stretches with its segment.
    Pose2& last = band.poses.back();
    const Vec2 before = band.poses[band.poses.size() - 2].position();
    const double oldGap = (last.position() - before).norm(), gap = (end - before).norm();
    last.x = end.x;
    last.y = end.y;
    if (oldGap > 1e-9) {
      // Same speed and turn rate on the stretched segment: its interval and turn grow with it.
      const double stretch = gap / oldGap, prevTheta = band.poses[band.poses.size() - 2].theta;
      band.dt.back() *= stretch;
      last.theta = prevTheta + (last.theta - prevTheta) * stretch;
    }
    band.dt.back() = std::clamp(std::max(band.dt.back(), gap / problem.vehicle.v_max), options.dt_min, options.dt_max);
    return band;
  }
};

TebPlanner::TebPlanner(const TebOptions& options) : impl_(std::make_unique<Impl>(options)) {}
TebPlanner::~TebPlanner() = default;
TebPlanner::TebPlanner(TebPlanner&&) noexcept = default;
TebPlanner& TebPlanner::operator=(TebPlanner&&) noexcept = default;

void TebPlanner::reset() { impl_->warm = WarmStart{}; }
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
      impl_->warm = WarmStart{};
    }
    out.solve_ms = msSince(t0);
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

  TebNlpSetup setup;
  setup.options = o;
  setup.v_max = problem.vehicle.v_max;
  setup.omega_max = problem.vehicle.omega_max;
  setup.v_start = vStart;
  setup.omega_start = omegaStart;
  setup.end_at_rest = endAtRest;
  setup.clearance = problem.clearance;
  setup.obstacles = problem.obstacles;
  setup.walls = problem.walls;
  setup.reference = window;

  // First attempt: the warm band (or a fresh one). Should it fail, fresh bands that pass the obstacles
  // differently: later (crossing obstacles go first), then on their other sides.
  int shift = -1;
  TebBand band = impl_->startingBand(problem, window, vStart, endAtRest, shift);
  const bool isWarm = shift >= 0;
  std::vector<int> origin;  // per pose: its index in the previous cycle's band, -1 if new
  resizeBand(band, o, &origin);
  for (int& i : origin)
    if (i >= 0) i += shift;
  // Multipliers carry over from a warm band that needed no detour (a new obstacle changes them all).
  const bool carry = !deflect(band, problem, false) && isWarm;
  Attempt attempt = impl_->optimise(problem, setup, band, carry ? &origin : nullptr, isWarm);
  const bool moving = std::any_of(problem.obstacles.begin(), problem.obstacles.end(),
                                  [](const LocalObstacle& ob) { return ob.changesWithTime(); });
  const std::pair<double, bool> retries[] = {{kLaterPace, false}, {1.0, true}};
  for (const auto& [pace, flip] : retries) {
    if (attempt.status == LocalStatus::Ok) break;
    if (pace != 1.0 && !moving) continue;
    TebBand fresh = initialBand(problem.start, window, vStart, problem.vehicle.v_max, endAtRest, o, pace);
    resizeBand(fresh, o);
    deflect(fresh, problem, flip);
    Attempt again = impl_->optimise(problem, setup, fresh, nullptr, false);
    again.iterations += attempt.iterations;
    attempt = std::move(again);
  }
  out.iterations = attempt.iterations;
  out.poses = attempt.band.poses;
  out.dt = attempt.band.dt;
  if (attempt.status != LocalStatus::Ok) return finish(attempt.status, attempt.message);
  const TebBand& b = attempt.band;
  out.v = std::clamp(std::hypot(b.poses[1].x - b.poses[0].x, b.poses[1].y - b.poses[0].y) / b.dt[0], 0.0,
                     problem.vehicle.v_max);
  out.omega = std::clamp((b.poses[1].theta - b.poses[0].theta) / b.dt[0], -problem.vehicle.omega_max,
                         problem.vehicle.omega_max);
  return finish(LocalStatus::Ok, attempt.message);
}

}  // namespace lightnav::local
