#pragma once
// The files of one run (docs/architecture.md): metrics.json, trajectory.csv, plan.csv, settings.ini,
// trajectory.png, timeseries.png and report.html, each written atomically (temporary name, then
// rename), metrics.json last.
#include <string>

#include "lightnav/common/json_writer.h"
#include "lightnav/rig/scenario_run.h"
#include "lightnav/planning/problem.h"
#include "lightnav/world/scenario.h"

namespace lightnav::report {

// metrics.json. Timing fields (plan_time_ms, wall_time_s, real_time_factor) are the only ones that
// differ between two runs of the same scenario and seed.
std::string metricsJson(const rig::RunResult& r, std::uint64_t seed);
// The same fields as an object (the HTML report's metrics table lists exactly these).
JsonObject metricsObject(const rig::RunResult& r, std::uint64_t seed);
std::string trajectoryCsv(const rig::RunResult& r);
// trajectory.csv rows; `estimated` adds est_x, est_y, est_theta (the pose the car drove on).
std::string trajectoryCsv(const std::vector<nav::RunSample>& samples, bool estimated);
std::string planCsv(const planning::PlanResult& plan);
// The top-view figure of a run (plan and driven path), or of a plan alone when `run` is null.
std::string trajectoryPng(const world::Scenario& s, const planning::PlanningProblem& problem,
                          const planning::PlanResult& plan, const std::vector<Circle>& srp,
                          const rig::RunResult* run, const std::string& title);

// settings.ini: every setting the run used (Config::effective), its target as [run] target; loading
// it gives the same scenario, so `lightnav run settings.ini` repeats the run.
std::string runSettingsIni(const world::Scenario& s, const rig::RunResult& r);

void writeRunOutputs(const std::string& dir, const world::Scenario& s, const rig::RunResult& r);

}  // namespace lightnav::report
