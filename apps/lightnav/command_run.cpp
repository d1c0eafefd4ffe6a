// lightnav run: drive the simulated car to one target (or all) and write the run's outputs.
#include <cstdio>
#include <iostream>

#include "cli_args.h"
#include "commands.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/rig/scenario_run.h"
#include "lightnav/report/run_outputs.h"
#include "output_dir.h"
#include "scenario_args.h"

namespace lightnav::cli {
namespace {

std::vector<OptionSpec> runOptionSpecs() {
  auto specs = scenarioOptionSpecs();
  specs.push_back({"out", true, false, "DIR for the outputs (default runs/<scenario>-<target>-<planner>; with --target all, the parent of those)"});
  specs.push_back({"atlas", true, false, "DIR written by lightnav map: the planners see its mapped obstacles, not the scenario's"});
  specs.push_back({"record", false, false, "also write run.rawlog (RGB-D frames, odometry, ground truth) and groundtruth.txt"});
  specs.push_back({"help", false, false, "show this help"});
  return specs;
}

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

int runCommand(const std::vector<std::string>& argv) {
  const auto specs = runOptionSpecs();
  const Args args(argv, "run", specs);
  if (args.has("help")) {
    std::cout << "usage: lightnav run SCENARIO.ini [options]\n"
                 "Drives the simulated car from the scenario's start to a target and writes metrics.json,\n"
                 "trajectory.csv, plan.csv, trajectory.png, timeseries.png (min h, omega, x, y, theta over time)\n"
                 "and report.html (all of it on one self-contained page). Exit 0: goal reached; 3: not reached\n"
                 "(collision, timeout, deadlock: see metrics.json reason); 2: bad input.\n\n"
              << optionsHelp(specs);
    return 0;
  }
  if (args.positional().size() != 1) throw Error("run: expected one SCENARIO.ini (see lightnav run --help)");
  const world::Scenario s = loadScenarioFromArgs(args.positional()[0], args);
  const auto targets = selectTargets(s, args);
  const bool many = args.value("target").value_or("") == "all";
  const std::string base = args.value("out").value_or(many ? "runs" : "");
  auto runDir = [&](const std::string& t) {
    const std::string leaf = s.name + "-" + t + "-" + s.run.planner;
    if (many) return base + "/" + leaf;
    return base.empty() ? "runs/" + leaf : base;
  };
  for (const auto& t : targets) checkOutputDirUsable(runDir(t));

  int failures = 0;
  std::string table = "| target | reached | reason | collisions | time (s) | path (m) | min clearance (m) | min h | omega sign changes | plan (ms) |\n"
                      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& t : targets) {
    const std::string dir = runDir(t);
    rig::RunOptions options;
    if (args.has("record")) options.record_dir = dir;
    if (const auto atlas = args.value("atlas")) options.map_dir = *atlas;
    const rig::RunResult r = rig::runScenario(s, t, options);
    report::writeRunOutputs(dir, s, r);
    failures += r.goal_reached ? 0 : 1;
    std::cerr << "lightnav: " << s.name << " " << t << ": " << (r.goal_reached ? "goal reached" : "not reached (" + r.reason + ")")
              << ", path " << fixed(r.path_length_m, 2) << " m, min clearance " << fixed(r.min_clearance_m, 3)
              << " m, " << r.collisions << " collision(s) -> " << dir << "\n";
    table += "| " + t + " | " + (r.goal_reached ? "yes" : "no") + " | " + r.reason + " | " + std::to_string(r.collisions) +
             " | " + (r.goal_reached ? fixed(r.time_to_goal_s, 1) : "-") + " | " + fixed(r.path_length_m, 2) + " | " +
             fixed(r.min_clearance_m, 3) + " | " + fixed(r.min_h, 4) + " | " + std::to_string(r.omega.sign_changes) +
             " | " + fixed(r.plan_time_ms, 2) + " |\n";
  }
  if (many) std::cout << table;
  return failures == 0 ? 0 : 3;
}

}  // namespace lightnav::cli
