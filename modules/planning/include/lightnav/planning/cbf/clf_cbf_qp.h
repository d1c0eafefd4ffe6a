#pragma once
// One step of the CLF-CBF-QP-SRP controller: builds the paper's QP (eq. 23) at a state, solves it
// with the configured solver, and applies a defined safe fallback when it is infeasible.
#include <memory>
#include <vector>

#include "lightnav/planning/cbf/cbf_options.h"
#include "lightnav/planning/cbf/clf_cbf_terms.h"
#include "lightnav/planning/grid_route.h"
#include "lightnav/planning/planner.h"
#include "lightnav/planning/qp/qp_problem.h"
#include "lightnav/planning/srp.h"

namespace lightnav::planning {

// Builds the QP in z = (v, omega, delta) at state s with the previous command u_last.
QpProblem buildClfCbfQp(const CbfOptions& o, const LieTerm& clf, const std::vector<LieTerm>& barriers,
                        const VehicleLimits& limits, double last_v, double last_omega);

std::unique_ptr<QpSolver> makeQpSolver(const std::string& name);

class ClfCbfController : public Controller {
 public:
  ClfCbfController(const CbfOptions& options, const PlanningProblem& problem);
  ControlOutput compute(const ControlInput& in) override;
  // With a guide route: the route length left (so going round a cluster counts as progress), plus
  // the turn still to make toward the sub-goal at v_max / omega_max metres per radian (so turning in
  // place counts too), continuous over re-routes.
  std::optional<double> distanceToGo(const Pose2& pose) const override;
  // guide = grid found no route on the geometry the barriers enforce: the goal has no path.
  bool noPath() const { return no_path_; }
  // How often a stall made the controller block a gap and search the route again.
  int reroutes() const { return reroutes_; }
  // The barriers that entered the last QP (for diagnostics and tests).
  const std::vector<LieTerm>& lastBarriers() const { return barriers_; }
  // The sub-goal route (empty with guide = none, or when no route was found).
  const std::vector<Vec2>& guideRoute() const { return carrot_.route(); }

 private:
  void collectBarriers(const Pose2& s);
  // The guide route from `from` on the enforced geometry plus `blocked_` (tried at the preferred
  // margin first, then at half of it, then on the enforced geometry itself); nullopt if none.
  std::optional<std::vector<Vec2>> searchRoute(const Vec2& from, const std::vector<Circle>& blocked) const;
  // Blocks the narrowest place of the route ahead of the car and re-routes; false if no other route.
  bool rerouteAround(const Pose2& pose);
  // The turn from the heading to the sub-goal, measured with `branch`, as metres at v_max / omega_max.
  double turnToGo(const Pose2& pose, double branch) const;
  QpSolution solveAt(const Pose2& s, const Vec2& aim, const ControlInput& in, double branch);
  CbfOptions o_;
  PlanningProblem problem_;
  CircleIndex index_;
  std::optional<double> fixed_heading_;
  std::unique_ptr<QpSolver> solver_;
  std::vector<LieTerm> barriers_;
  std::vector<int> near_;
  // Which way round the heading error is measured while the car faces away from the target (0 or
  // +-2 pi): when a barrier blocks the turn the CLF asks for, the car commits to turning the other way.
  double branch_ = 0.0;
  RouteCarrot carrot_;
  bool no_path_ = false;
  Vec2 aim_;                        // the sub-goal of the last compute()
  bool has_aim_ = false;
  std::vector<Circle> blocked_;     // places a stall closed to the route
  double progress_offset_ = 0;      // distanceToGo's shift at the re-routes (m)
  double stall_best_ = 0, stall_since_ = 0;
  bool stall_started_ = false;
  int reroutes_ = 0;
};

}  // namespace lightnav::planning
