#include "lightnav/report/run_outputs.h"

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/csv_writer.h"
#include "lightnav/common/json_writer.h"
#include "lightnav/common/text.h"
#include "lightnav/report/html_report.h"
#include "lightnav/report/time_series_figure.h"
#include "lightnav/report/top_view.h"

namespace lightnav::report {

std::string metricsJson(const rig::RunResult& r, std::uint64_t seed) { return metricsObject(r, seed).str(); }

JsonObject metricsObject(const rig::RunResult& r, std::uint64_t seed) {
  JsonObject j;
  j.add("scenario", r.scenario)
      .add("target", r.target)
      .add("planner", r.planner)
      .add("localization", r.localization)
      .add("local_planner", r.local_planner)
      .add("seed", (long long)seed)
      .add("goal_reached", r.goal_reached)
      .add("reason", r.reason)
      .add("collisions", r.collisions)
      .add("collisions_while_moving", r.collisions_while_moving)
      .add("time_to_goal_s", r.time_to_goal_s)
      .add("path_length_m", r.path_length_m)
      .add("plan_length_m", r.plan.pathLength())
      .add("plan_status", std::string(planning::toString(r.plan.status)))
      .add("min_clearance_m", r.min_clearance_m)
      .add("min_time_to_collision_s", r.min_time_to_collision_s)
      .add("min_h", r.min_h)
      .add("omega_sign_changes", r.omega.sign_changes)
      .add("max_abs_omega", r.omega.max_abs)
      .add("rms_omega_rate", r.omega.rms_rate)
      .add("fallback_cycles", r.fallback_cycles)
      .add("stop_check_cycles", r.stop_check_cycles)
      .add("sim_time_s", r.sim_time_s)
      .add("plan_time_ms", r.plan_time_ms)
      .add("wall_time_s", r.wall_time_s)
      .add("real_time_factor", r.real_time_factor);
  if (r.localization == "vslam")
    j.add("ate_rmse_m", r.ate_rmse_m)
        .add("max_pose_error_m", r.max_pose_error_m)
        .add("tracked_frames", (long long)r.tracked_frames)
        .add("lost_frames", (long long)r.lost_frames)
        .add("reloc_error_m", r.reloc_error_m)
        .add("reloc_error_deg", r.reloc_error_deg)
        .add("reloc_time_s", r.reloc_time_s);
  if (r.localization == "vslam")
    j.add("relocalizations", (long long)r.relocalizations)
        .add("lost_episodes", (long long)r.lost_episodes)
        .add("longest_loss_s", r.longest_loss_s)
        .add("search_cycles", r.search_cycles);
  j.add("dropped_frames", (long long)r.dropped_frames).add("kidnapped", r.kidnapped);
  // The wrong map and start of [faults], as applied (the obstacles by their true centres, x y in m).
  if (r.map_faults.any() || r.start_offset_m > 0) {
    const auto xy = [](const Vec2& p) { return formatNumber(p.x) + " " + formatNumber(p.y); };
    std::string dropped;
    for (const Vec2& c : r.map_faults.dropped) dropped += (dropped.empty() ? "" : "; ") + xy(c);
    j.add("fault_shifted_obstacle", r.map_faults.shifted ? xy(r.map_faults.shifted_from) + " -> " + xy(r.map_faults.shifted_to) : "")
        .add("fault_dropped_obstacles", dropped)
        .add("fault_start_offset_m", r.start_offset_m);
  }
  return j;
}

std::string trajectoryCsv(const rig::RunResult& r) { return trajectoryCsv(r.trajectory, r.localization == "vslam"); }

std::string trajectoryCsv(const std::vector<nav::RunSample>& samples, bool estimated) {
  std::vector<std::string> columns = {"t", "x", "y", "theta", "v", "omega", "min_h", "clearance"};
  if (estimated) columns.insert(columns.end(), {"est_x", "est_y", "est_theta"});
  CsvTable t(columns);
  for (const auto& s : samples) {
    t.row().cell(s.t).cell(s.pose.x).cell(s.pose.y).cell(s.pose.theta).cell(s.v).cell(s.omega).cell(s.min_h).cell(s.clearance);
    if (estimated) t.cell(s.estimate.x).cell(s.estimate.y).cell(s.estimate.theta);
  }
  return t.str();
}

std::string planCsv(const planning::PlanResult& plan) {
  CsvTable t({"t", "x", "y", "theta", "v", "omega"});
  for (const auto& s : plan.trajectory)
    t.row().cell(s.t).cell(s.pose.x).cell(s.pose.y).cell(s.pose.theta).cell(s.v).cell(s.omega);
  return t.str();
}

std::string trajectoryPng(const world::Scenario& s, const planning::PlanningProblem& problem,
                          const planning::PlanResult& plan, const std::vector<Circle>& srp,
                          const rig::RunResult* run, const std::string& title) {
  TopView view(s);
  view.drawTitle(title);
  view.drawObstacles(s);
  view.drawCircles(srp, {230, 140, 40}, "SRP safety circle (r_s + r_O)");
  if (run) {  // the driven path first, so the (dashed) plan stays visible on top of it
    std::vector<Vec2> driven;
    for (const auto& p : run->trajectory) driven.push_back(p.pose.position());
    view.drawPath(driven, {200, 30, 30}, 3, "driven (truth)");
    if (!run->trajectory.empty()) view.drawCar(run->trajectory.back().pose, s.car.length, s.car.width, {200, 30, 30});
  }
  std::vector<Vec2> planned;
  for (const auto& p : plan.trajectory) planned.push_back(p.pose.position());
  view.drawPath(planned, {40, 90, 220}, run ? 1 : 2, "global plan", run != nullptr);
  view.drawCar(problem.start, s.car.length, s.car.width, {20, 140, 20});
  view.drawMarker(problem.start.position(), {20, 140, 20}, "start");
  view.drawMarker(problem.goal, {170, 0, 170}, "target");
  return view.encodePng();
}

std::string runSettingsIni(const world::Scenario& s, const rig::RunResult& r) {
  Config settings = s.config.effective();
  settings.set("run", "target", r.target);
  return settings.toText({"lightnav run " + s.name + ", target " + r.target + ": the effective settings, every key with the",
                          "value the run used (defaults included). `lightnav run settings.ini` repeats the run",
                          "(give it the same --atlas DIR and --record, if the run had them)."});
}

void writeRunOutputs(const std::string& dir, const world::Scenario& s, const rig::RunResult& r) {
  makeDirectories(dir);
  const std::string title = s.name + "  target " + r.target + "  planner " + r.planner + "  reason " + r.reason;
  const std::string topView = trajectoryPng(s, r.problem, r.plan, r.srp_circles, &r, title);
  const std::string timeSeries = timeSeriesPng(r.trajectory, title);
  const JsonObject metrics = metricsObject(r, s.seed);
  // The figures and tables first, then the report that embeds them, metrics.json last: its presence
  // marks a complete output folder.
  writeFileAtomically(joinPath(dir, "trajectory.png"), topView);
  writeFileAtomically(joinPath(dir, "timeseries.png"), timeSeries);
  writeFileAtomically(joinPath(dir, "trajectory.csv"), trajectoryCsv(r));
  writeFileAtomically(joinPath(dir, "plan.csv"), planCsv(r.plan));
  const std::vector<HtmlFigure> figures = {
      {"trajectory.png", "top view: obstacles, SRP safety circles, global plan (dashed), driven path", topView},
      {"timeseries.png", "min h, omega and the pose over time (the paper's Fig. 9)", timeSeries}};
  writeFileAtomically(joinPath(dir, "report.html"), runReportHtml(s, r, metrics, figures));
  writeFileAtomically(joinPath(dir, "settings.ini"), runSettingsIni(s, r));
  if (!r.tracker_tum.empty())
    writeFileAtomically(joinPath(dir, "tracker.txt"), "# lightnav run " + s.name + ": tracker camera poses, timestamp tx ty tz qx qy qz qw\n" + r.tracker_tum);
  writeFileAtomically(joinPath(dir, "metrics.json"), metrics.str());
}

}  // namespace lightnav::report
