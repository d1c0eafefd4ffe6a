#pragma once
// `local_planner = teb`: the car follows the global reference through the Timed-Elastic-Band local
// planner (lightnav::local). Each cycle the part of the global plan ahead of the car, up to the
// band's look-ahead distance, becomes the band's reference; the band keeps its clearance from the
// mapped obstacles (discs along their outlines) and from what the local obstacle layer saw that the
// map does not hold. The clearance grows with the pose's
// uncertainty (k sigma of the localisation). The first band segment is the command; without a
// feasible band the car stops. When what the map did not hold blocks the global reference, the
// global planner re-plans from the car's pose with those obstacles added (at most once per
// replan_period), as Nav2's planner server does: the band follows a reference that goes around.
#include <functional>
#include <memory>
#include <vector>

#include "lightnav/local/local_problem.h"
#include "lightnav/local/teb_options.h"
#include "lightnav/planning/planner.h"

namespace lightnav::local {
class TebPlanner;
}

namespace lightnav::nav {

class LocalObstacleLayer;

struct TebControllerOptions {
  local::TebOptions teb;
  // The band's clearance is teb.min_obstacle_dist + uncertainty_factor * sigma, sigma the 1-sigma
  // position uncertainty of the pose the car drives on (m).
  double uncertainty_factor = 2.0;
  double final_turn_gain = 1.5;  // in-place turn to a target heading at the goal (1/s)
  double mapped_outline_spacing = 0.2;  // distance between the discs along a mapped outline (m)
  // Mapped outline discs farther than this from the car are not handed to the band (m); the band
  // itself drops what is beyond its obstacle_range.
  double mapped_obstacle_range = 2.5;
  double replan_period = 1.0;    // least simulated time between two global re-plans (s)

  // Reads [teb] (local::TebOptions) and [teb_controller] (the rest, docs/scenario-format.md);
  // unknown keys and out-of-range values are Errors naming the section and key.
  static TebControllerOptions load(const Config& config);
};

class TebController : public planning::Controller {
 public:
  // `plan`: the global reference. `layer` (may be null): the unmapped obstacles. `replanner` (may be
  // null: no re-planning): the global planner that made `plan`. `pose_sigma` (may be empty: 0): the
  // current 1-sigma position uncertainty (m).
  TebController(const planning::PlanningProblem& problem, const planning::PlanResult& plan,
                const TebControllerOptions& options, LocalObstacleLayer* layer,
                planning::GlobalPlanner* replanner = nullptr, std::function<double()> pose_sigma = {});
  ~TebController() override;

  planning::ControlOutput compute(const planning::ControlInput& in) override;
  std::optional<double> distanceToGo(const Pose2& pose) const override;
  std::vector<Pose2> localPath() const override;  // the last cycle's band while it was feasible

  // The last cycle's band (empty before the first and at the goal), and how many cycles had no feasible band.
  const local::LocalPlan& lastBand() const { return last_; }
  int infeasibleCycles() const { return infeasible_; }
  int replans() const { return replans_; }

 private:
  // The reference sample nearest to `p`, searched forward from the last one (progress is monotone).
  std::size_t advanceProgress(const Vec2& p);
  // Makes `plan` the reference (the goal appended when it ends short), progress at its start.
  void setReference(const planning::PlanResult& plan, const Pose2& from);
  // Re-plans from `pose` with the layer's obstacles added when one of them blocks the reference.
  void replanIfBlocked(const planning::ControlInput& in);
  local::LocalProblem localProblem(const planning::ControlInput& in);

  planning::PlanningProblem problem_;
  std::vector<Pose2> reference_;   // the global plan's poses, goal appended when the plan ends short
  std::vector<double> arc_;        // arc length of reference_ up to each pose (m)
  std::vector<Circle> mapped_;     // discs along the mapped obstacles' outlines
  TebControllerOptions options_;
  LocalObstacleLayer* layer_;
  planning::GlobalPlanner* replanner_;
  double last_replan_t_ = -1e9;
  bool plan_reached_ = false;      // the reference's plan reached the goal
  int replans_ = 0;
  std::function<double()> pose_sigma_;
  std::unique_ptr<local::TebPlanner> teb_;
  std::size_t progress_ = 0;
  double progress_offset_ = 0;     // distanceToGo's shift at the re-plans, so it runs on continuously (m)
  local::LocalPlan last_;
  int infeasible_ = 0;
};

}  // namespace lightnav::nav
