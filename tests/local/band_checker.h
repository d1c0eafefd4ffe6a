#pragma once
// An independent check of a local plan against every constraint the TEB promises, written from the
// problem statement (not from the planner's NLP code): the band starts at the car, ends on the
// reference, moves along its mean heading, forward, within the speed and acceleration limits (from
// the car's speeds, and to rest at a goal), and keeps the clearance from every obstacle at the times
// the band predicts and from every wall's face.
#include <string>
#include <vector>

#include "lightnav/local/local_problem.h"
#include "lightnav/local/teb_options.h"

namespace lightnav::local::test {

struct CheckTolerances {
  double position = 1e-6;      // start and end placement (m)
  double lateral = 1e-3;       // sideways slip of a segment against its mean heading (m)
  double distance = 1e-3;      // obstacle clearance and forward driving (m)
  double speed = 1e-3;         // linear (m/s) and angular (rad/s) velocity limits
  double acceleration = 1e-2;  // linear (m/s^2) and angular (rad/s^2) acceleration limits
  double time = 1e-9;          // dt bounds (s)
};

// Every violated constraint as a sentence; empty when the plan is sound.
std::vector<std::string> checkPlan(const LocalProblem& problem, const LocalPlan& plan, const TebOptions& options,
                                   const CheckTolerances& tol = {});

}  // namespace lightnav::local::test
