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
  // With a guide route: the route length left (so going round a cluster counts as progress).
  std::optional<double> distanceToGo(const Pose2& pose) const override;
  // The barriers that entered the last QP (for diagnostics and tests).
  const std::vector<LieTerm>& lastBarriers() const { return barriers_; }
  // The sub-goal route (empty with guide = none, or when no route was found).
  const std::vector<Vec2>& guideRoute() const { return carrot_.route(); }

 private:
  void collectBarriers(const Pose2& s);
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
};

}  // namespace lightnav::planning
