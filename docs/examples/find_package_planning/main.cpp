// Loads a scenario with lightnav::world, plans from the car's start to one of its targets with
// lightnav::planning's "cbf" planner (options from the scenario's [planner.cbf] section) and prints
// the plan's status and length.
//   plan_paper_room SCENARIO.ini [TARGET]      (default: the scenario's first target)
// Exit codes: 0 goal reached by the plan, 3 not reached, 2 bad input.
#include <cstdio>
#include <string>

#include <lightnav/common/error.h>
#include <lightnav/planning/planner_registry.h>
#include <lightnav/planning/scenario_problem.h>
#include <lightnav/world/scenario_loader.h>

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: %s SCENARIO.ini [TARGET]\n", argv[0]);
    return 2;
  }
  try {
    const lightnav::world::Scenario scenario = lightnav::world::loadScenario(argv[1]);
    const lightnav::world::Target* target =
        argc == 3 ? scenario.findTarget(argv[2]) : &scenario.targets.front();
    if (target == nullptr) throw lightnav::Error(std::string(argv[1]) + ": no target '" + argv[2] + "'");

    const auto problem = lightnav::planning::problemFromScenario(scenario, *target);
    const auto planner = lightnav::planning::makePlanner("cbf", scenario.config);
    const auto plan = planner->plan(problem);
    std::printf("%s target %s: planner %s, %s, path length %.2f m (%zu samples)\n", scenario.name.c_str(),
                target->name.c_str(), planner->name().c_str(), lightnav::planning::toString(plan.status),
                plan.pathLength(), plan.trajectory.size());
    return plan.reached() ? 0 : 3;
  } catch (const lightnav::Error& e) {
    std::fprintf(stderr, "plan_paper_room: error: %s\n", e.what());
    return 2;
  }
}
