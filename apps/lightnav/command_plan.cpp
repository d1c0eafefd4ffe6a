// lightnav plan: the global plan only, no simulation.
#include <cstdio>
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/common/json_writer.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/srp.h"
#include "lightnav/report/run_outputs.h"
#include "output_dir.h"
#include "scenario_args.h"

namespace lightnav::cli {

int planCommand(const std::vector<std::string>& argv) {
  auto specs = scenarioOptionSpecs();
  specs.push_back({"out", true, false, "DIR for plan.csv, plan.json, plan.png (default runs/<scenario>-<target>-<planner>-plan)"});
  specs.push_back({"help", false, false, "show this help"});
  const Args args(argv, "plan", specs);
  if (args.has("help")) {
    std::cout << "usage: lightnav plan SCENARIO.ini [options]\n"
                 "Plans the global reference to one target without simulating: writes plan.csv,\n"
                 "plan.json and plan.png. Exit 0: the plan reaches the target; 3: it does not.\n\n"
              << optionsHelp(specs);
    return 0;
  }
  if (args.positional().size() != 1) throw Error("plan: expected one SCENARIO.ini (see lightnav plan --help)");
  const world::Scenario s = loadScenarioFromArgs(args.positional()[0], args);
  const auto targets = selectTargets(s, args);
  if (targets.size() != 1) throw Error("plan: --target all is not supported (expected one target name)");
  const std::string dir = args.value("out").value_or("runs/" + s.name + "-" + targets[0] + "-" + s.run.planner + "-plan");
  checkOutputDirUsable(dir);

  const auto problem = planning::problemFromScenario(s, *s.findTarget(targets[0]));
  const auto circles = planning::srpCircles(problem.obstacles, problem.vehicle.safe_radius);
  auto planner = planning::makePlanner(s.run.planner, s.config);
  const planning::PlanResult plan = planner->plan(problem);
  double minH = std::numeric_limits<double>::infinity();
  for (const auto& p : plan.trajectory) minH = std::min(minH, planning::minSrpBarrier(circles, p.pose.position()));

  makeDirectories(dir);
  writeFileAtomically(joinPath(dir, "plan.png"),
                      report::trajectoryPng(s, problem, plan, circles, nullptr, s.name + "  target " + targets[0] + "  plan " + s.run.planner));
  writeFileAtomically(joinPath(dir, "plan.csv"), report::planCsv(plan));
  JsonObject j;
  j.add("scenario", s.name).add("target", targets[0]).add("planner", s.run.planner)
      .add("status", std::string(planning::toString(plan.status))).add("message", plan.message)
      .add("path_length_m", plan.pathLength()).add("steps", int(plan.trajectory.size()))
      .add("infeasible_steps", plan.infeasible_steps).add("min_h", minH).add("plan_time_ms", plan.plan_time_ms);
  writeFileAtomically(joinPath(dir, "plan.json"), j.str());
  char line[256];
  std::snprintf(line, sizeof line, "lightnav: plan %s %s: %s, %.2f m in %.2f ms -> %s\n", s.name.c_str(), targets[0].c_str(),
                plan.reached() ? "reaches the target" : planning::toString(plan.status), plan.pathLength(), plan.plan_time_ms, dir.c_str());
  std::cerr << line;
  return plan.reached() ? 0 : 3;
}

}  // namespace lightnav::cli
