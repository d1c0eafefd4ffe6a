#pragma once
// What the baseline planners' tests (APF, Voronoi) check the same way: the test rooms they share,
// the car's limits along a plan, the clearance of a plan, and an options section's unknown key.
#include <functional>
#include <string>

#include "lightnav/planning/problem.h"

namespace lightnav::testutil {

// No obstacles, start (-3, -2) heading +x, goal (3, 2).
planning::PlanningProblem emptyRoom();

// Smallest distance from the car's centre to a wall or an obstacle's footprint (rectangle, or disc
// for round obstacles) at point q; along a whole plan.
double centreClearance(const planning::PlanningProblem& p, const Vec2& q);
double minCentreClearance(const planning::PlanningProblem& p, const planning::PlanResult& r);

// Every command finite, 0 <= v <= v_max, |omega| <= omega_max.
void expectWithinLimits(const planning::PlanningProblem& p, const planning::PlanResult& r);

// `load` must throw lightnav::Error naming the misspelt key and the key it resembles.
void expectUnknownKeyRejected(const std::function<void()>& load, const std::string& typo, const std::string& meant);

}  // namespace lightnav::testutil
