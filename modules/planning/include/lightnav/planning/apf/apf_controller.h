#pragma once
// The APF baseline's controller: the unicycle turns toward the force -grad U with a saturated
// proportional heading law and drives forward, slower the larger its heading error and the nearer
// the goal. It has no memory and no escape strategy: in a local minimum it stalls or oscillates,
// which the rollout's progress monitor reports as a deadlock.
#include "lightnav/planning/apf/apf_options.h"
#include "lightnav/planning/apf/apf_potential.h"
#include "lightnav/planning/planner.h"

namespace lightnav::planning {

class ApfController : public Controller {
 public:
  ApfController(const ApfOptions& options, const PlanningProblem& problem);
  ControlOutput compute(const ControlInput& in) override;
  const ApfPotential& potential() const { return potential_; }

 private:
  ApfOptions o_;
  PlanningProblem problem_;
  ApfPotential potential_;
};

}  // namespace lightnav::planning
