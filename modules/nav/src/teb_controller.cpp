#include "lightnav/nav/teb_controller.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "lightnav/local/teb_planner.h"
#include "lightnav/nav/local_obstacle_layer.h"

namespace lightnav::nav {
namespace {

// How far ahead of the last progress point the nearest-sample search looks (m): far enough for a
// control period's motion and a localisation jump, short enough never to skip a loop of the path.
constexpr double kProgressWindow = 1.0;
// The longest reference window (m), when obstacles the map did not hold block the global plan.
constexpr double kMaxWindow = 6.0;
// How far inside the clearance of an obstacle the car may start a band (m): see localProblem().
constexpr double kStartMargin = 0.02;
// A plan ending closer than this to the goal (m) ends at the goal; farther, the goal is appended.
constexpr double kGoalJoin = 0.01;
// Without a band the car turns in place toward the reference when its first point this far ahead
// (m) lies more than kTurnToReference (rad) off the car's heading; otherwise it stops.
constexpr double kReferenceAhead = 0.3;
constexpr double kTurnToReference = 0.8;

// A mapped obstacle as discs of radius spacing/2 centred along its outline at most `spacing` apart:
// every point of the outline is inside a disc, so keeping a clearance c from the discs keeps c from
// the outline. It follows the true footprint, where the enclosing circle of the global planner's SRP
// would narrow the 2 m corridors between the paper room's tables to 1.1 m (no room for a detour
// around a box). A round obstacle is its own disc.
void appendOutlineDiscs(const planning::MapObstacle& o, double spacing, std::vector<Circle>& out) {
  if (o.round) {
    out.push_back({o.rect.center, o.rect.length / 2});
    return;
  }
  const std::array<Vec2, 4> c = o.rect.corners();
  for (int e = 0; e < 4; ++e) {
    const Vec2 a = c[e], b = c[(e + 1) % 4];
    const int pieces = std::max(1, int(std::ceil((b - a).norm() / spacing)));
    for (int k = 0; k < pieces; ++k) out.push_back({a + (b - a) * (double(k) / pieces), spacing / 2});
  }
}

// The room's four walls for the band, faces inward. Without them a band could end in a wall (a car
// started facing a corner drove into it and waited there on the depth stop check).
std::vector<local::LocalWall> roomWalls(const planning::RoomBounds& room) {
  return {{{0, 1}, room.min_y}, {{-1, 0}, -room.max_x}, {{0, -1}, -room.max_y}, {{1, 0}, room.min_x}};
}

// True when `p` is within `clearance` of some obstacle's boundary.
bool withinClearance(const Vec2& p, const std::vector<local::LocalObstacle>& obstacles, double clearance) {
  for (const local::LocalObstacle& o : obstacles)
    if ((p - o.center).norm() < o.radius + clearance) return true;
  return false;
}

}  // namespace

TebController::TebController(const planning::PlanningProblem& problem, const planning::PlanResult& plan,
                             const TebControllerOptions& options, LocalObstacleLayer* layer,
                             planning::GlobalPlanner* replanner, std::function<double()> pose_sigma)
    : problem_(problem), options_(options), layer_(layer), replanner_(replanner), pose_sigma_(std::move(pose_sigma)),
      teb_(std::make_unique<local::TebPlanner>(options.teb)) {
  setReference(plan, problem.start);
  for (const planning::MapObstacle& o : problem.obstacles) appendOutlineDiscs(o, options.mapped_outline_spacing, mapped_);
}

void TebController::setReference(const planning::PlanResult& plan, const Pose2& from) {
  reference_.clear();
  plan_reached_ = plan.reached();
  for (const planning::TrajectorySample& s : plan.trajectory)
    if (reference_.empty() || (s.pose.position() - reference_.back().position()).norm() > 1e-6)
      reference_.push_back(s.pose);
  if (reference_.empty()) reference_.push_back(from);
  // The band ends where the reference does and the car stops there, so the reference must end at
  // the goal itself: a plan that stopped within the goal tolerance (a global planner's own test)
  // would leave the car at rest just inside, or, a millimetre off, just outside the tolerance.
  const Vec2 goal = problem_.goal;
  if ((reference_.back().position() - goal).norm() > kGoalJoin) {
    const Vec2 d = goal - reference_.back().position();
    reference_.push_back({goal.x, goal.y, std::atan2(d.y, d.x)});
  }
  if (problem_.goal_yaw) reference_.back().theta = *problem_.goal_yaw;
  arc_.assign(reference_.size(), 0.0);
  for (std::size_t i = 1; i < reference_.size(); ++i)
    arc_[i] = arc_[i - 1] + (reference_[i].position() - reference_[i - 1].position()).norm();
  progress_ = 0;
}

void TebController::replanIfBlocked(const planning::ControlInput& in) {
  if (!replanner_ || !layer_ || in.t - last_replan_t_ < options_.replan_period) return;
  const std::vector<local::LocalObstacle>& seen = layer_->obstacles();
  const double clearance = options_.teb.min_obstacle_dist;
  const double end = arc_[progress_] + options_.teb.max_global_plan_lookahead_dist + kProgressWindow;
  // A reference that runs through an obstacle the map lacks is re-planned, and so is one whose plan
  // ended short of the goal (a deadlock in front of what the planner then knew).
  bool blocked = !plan_reached_;
  for (std::size_t i = progress_; i < reference_.size() && arc_[i] <= end && !blocked; ++i)
    blocked = withinClearance(reference_[i].position(), seen, clearance);
  if (!blocked) return;
  last_replan_t_ = in.t;
  planning::PlanningProblem p = problem_;
  p.start = in.pose;
  for (const OrientedRect& r : layer_->rectangles()) p.obstacles.push_back({r, false});
  const planning::PlanResult plan = replanner_->plan(p);
  // A plan that does not reach the goal (a box moving across the way, seen where it was) replaces
  // only a reference that did not either; else the band goes around on the old one.
  if (plan.trajectory.size() < 2 || (!plan.reached() && plan_reached_)) return;
  // The progress measure goes on from where the old reference left it: a detour longer than what
  // was left would otherwise read as lost progress until the car had driven the difference, and the
  // navigator's deadlock check ended runs on a car driving round a box at full speed (measured:
  // paper_room_unmapped t1 with vslam on an atlas, "deadlock" at 11 s, 0.5 m/s).
  const double before = *distanceToGo(in.pose);
  setReference(plan, in.pose);
  progress_offset_ += before - *distanceToGo(in.pose);
  teb_->reset();
  ++replans_;
}

TebController::~TebController() = default;

std::size_t TebController::advanceProgress(const Vec2& p) {
  std::size_t best = progress_;
  double bestD = (reference_[progress_].position() - p).norm();
  for (std::size_t i = progress_ + 1; i < reference_.size() && arc_[i] - arc_[progress_] <= kProgressWindow; ++i) {
    const double d = (reference_[i].position() - p).norm();
    if (d < bestD) bestD = d, best = i;
  }
  progress_ = best;
  return best;
}

local::LocalProblem TebController::localProblem(const planning::ControlInput& in) {
  local::LocalProblem lp;
  lp.start = in.pose;
  lp.v = in.last_v;
  lp.omega = in.last_omega;
  lp.vehicle = problem_.vehicle;
  for (const Circle& c : mapped_)
    if ((c.center - in.pose.position()).norm() - c.radius <= options_.mapped_obstacle_range)
      lp.obstacles.push_back({c.center, c.radius, {}});
  if (layer_)
    for (const local::LocalObstacle& o : layer_->obstacles()) lp.obstacles.push_back(o);
  const double sigma = pose_sigma_ ? std::max(0.0, pose_sigma_()) : 0.0;
  lp.clearance = options_.teb.min_obstacle_dist + options_.uncertainty_factor * sigma;
  // An obstacle the car is already closer to than the clearance (a box seen late, a grown
  // uncertainty) shrinks to where the car is: the band may not come closer, but it can start. A wall
  // likewise moves back.
  for (local::LocalObstacle& o : lp.obstacles) {
    const double d = (in.pose.position() - o.center).norm() - lp.clearance - kStartMargin;
    if (d < o.radius) o.radius = std::max(0.0, d);
  }
  for (local::LocalWall w : roomWalls(problem_.room)) {
    const double d = w.distance(in.pose.position());
    if (d > options_.mapped_obstacle_range) continue;
    w.offset = std::min(w.offset, w.offset + d - lp.clearance - kStartMargin);
    lp.walls.push_back(w);
  }

  // The reference window: the global plan from the progress point on, up to the look-ahead distance.
  // Reference poses within the clearance of any obstacle (in practice one the map did not hold: the
  // global plan keeps clear of the mapped ones) are no via-points (they would pull the band into the
  // obstacle), and the window reaches past the blocked stretch, so the band never has to end inside.
  const auto blocked = [&](const Pose2& p) { return withinClearance(p.position(), lp.obstacles, lp.clearance); };
  const std::size_t first = advanceProgress(in.pose.position());
  double end = arc_[first] + options_.teb.max_global_plan_lookahead_dist;
  for (std::size_t i = first; i < reference_.size() && arc_[i] <= end; ++i) {
    if (!blocked(reference_[i])) {
      lp.reference.push_back(reference_[i]);
    } else if (arc_[i] + options_.teb.max_global_plan_lookahead_dist > end) {
      end = std::min(arc_[i] + options_.teb.max_global_plan_lookahead_dist, arc_[first] + kMaxWindow);
    }
  }
  lp.reference_ends_at_goal = !lp.reference.empty() && arc_.back() <= end && !blocked(reference_.back());
  if (lp.reference.empty()) lp.reference.push_back(reference_[first]);  // all blocked: the band says infeasible
  // The band needs a reference from about the car on: past the last planned pose (a plan that ended
  // short of the goal, then the goal), it runs from the car's pose.
  if (lp.reference.size() < 2) lp.reference.insert(lp.reference.begin(), in.pose);
  return lp;
}

planning::ControlOutput TebController::compute(const planning::ControlInput& in) {
  if (auto atGoal = planning::atGoalControl(problem_, in, options_.final_turn_gain)) {
    last_ = {};  // no band this cycle: the car turns in place at the goal
    return *atGoal;
  }
  replanIfBlocked(in);
  const local::LocalProblem lp = localProblem(in);
  last_ = teb_->plan(lp);
  if (!last_.ok()) {
    // Start the next cycle from a fresh band: a warm start from a band that could not be made
    // feasible tends to fail the same way again. Meanwhile stop, or turn in place toward the
    // reference where it lies well to one side: a band that must begin by turning round (a car
    // started facing a wall, its way behind it) can be one Ipopt does not finish, and from the same
    // pose the next cycle would fail the same way. A turn in place sweeps only the car's own safe
    // disc, which nothing enters while the car is clear.
    ++infeasible_;
    teb_->reset();
    for (const Pose2& r : lp.reference) {
      const Vec2 d = r.position() - in.pose.position();
      if (d.norm() < kReferenceAhead) continue;
      const double off = wrapToPi(std::atan2(d.y, d.x) - in.pose.theta);
      if (std::abs(off) > kTurnToReference) return {0.0, std::copysign(0.5 * problem_.vehicle.omega_max, off), true};
      break;
    }
    return {0.0, 0.0, true};
  }
  return {last_.v, last_.omega, false};
}

std::vector<Pose2> TebController::localPath() const { return last_.ok() ? last_.poses : std::vector<Pose2>{}; }

std::optional<double> TebController::distanceToGo(const Pose2& pose) const {
  // Along the reference from the progress point (the deadlock check wants progress along the path,
  // not toward the goal: a detour around a new obstacle first moves away from it), continued across
  // re-plans (progress_offset_).
  return (reference_[progress_].position() - pose.position()).norm() + (arc_.back() - arc_[progress_]) +
         progress_offset_;
}

}  // namespace lightnav::nav
