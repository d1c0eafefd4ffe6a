#include "lightnav/report/bench_report.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "lightnav/common/csv_reader.h"
#include "lightnav/common/csv_writer.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/planning/srp.h"
#include "lightnav/report/top_view.h"

namespace lightnav::report {
namespace {

const std::vector<std::string> kColumns = {"job", "scenario", "target", "planner", "repeat", "goal_reached", "reason",
                                           "collisions", "collisions_while_moving", "time_to_goal_s", "path_length_m", "omega_sign_changes",
                                           "max_abs_omega", "rms_omega_rate", "min_clearance_m", "min_h", "shortest_path_m",
                                           "start", "start_x_m", "start_y_m", "start_yaw_deg", "ate_m", "reloc_error_m", "map_reason", "coverage", "occupied_iou",
                                           "map_ate_m", "map_time_s", "plan_time_ms"};  // wall clock last

std::string fmt(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

double median(std::vector<double> v) { return percentile(std::move(v), 0.5); }

// The summary of a group of rows (one table line).
std::string summaryLine(const std::string& label, const std::vector<const studies::BenchRow*>& rows) {
  int ok = 0, collisions = 0, whileMoving = 0, exactNone = 0, reportedNone = 0;
  std::vector<double> len, ratio, osc, rms, plan;
  double minClear = INFINITY;
  for (const auto* r : rows) {
    ok += r->goal_reached ? 1 : 0;
    collisions += r->collisions;
    whileMoving += r->collisions_while_moving;
    if (r->goal_reached) len.push_back(r->path_length_m);
    if (r->goal_reached && r->shortest_path_m > 0) ratio.push_back(r->path_length_m / r->shortest_path_m);
    exactNone += std::isnan(r->shortest_path_m) ? 1 : 0;
    reportedNone += r->reason == "no_path" ? 1 : 0;
    osc.push_back(r->omega_sign_changes);
    rms.push_back(r->rms_omega_rate);
    plan.push_back(r->plan_time_ms);
    minClear = std::min(minClear, r->min_clearance_m);
  }
  return "| " + label + " | " + std::to_string(ok) + "/" + std::to_string(rows.size()) + " | " + std::to_string(collisions) +
         " | " + std::to_string(whileMoving) + " | " + fmt(median(len), 2) + " | " + fmt(median(ratio), 3) + " | " +
         fmt(percentile(ratio, 0.9), 3) + " | " + std::to_string(exactNone) + " / " + std::to_string(reportedNone) + " | " + fmt(median(osc), 0) + " | " + fmt(median(rms), 2) + " | " + fmt(minClear, 3) +
         " | " + fmt(median(plan), 2) + " | " + fmt(percentile(plan, 0.9), 2) + " |\n";
}

const char* kHeader =
    " | success | collisions | collisions while moving | path length (m, median of successes) | "
    "path / exact shortest (median of successes) | path / exact shortest (p90) | no path (exact / reported) | omega sign changes (median) | "
    "rms d omega/dt (rad/s^2, median) | min clearance (m) | plan time median (ms) | plan time p90 (ms) |\n";

// The full pipeline's tables: one line per map (the rooms' maps, each once), and the runs by start.
std::string pipelineMarkdown(const std::vector<studies::BenchRow>& rows) {
  std::vector<const studies::BenchRow*> maps;  // the first row of each scenario
  for (const auto& r : rows)
    if (!r.map_reason.empty() &&
        std::none_of(maps.begin(), maps.end(), [&](const studies::BenchRow* m) { return m->scenario == r.scenario; }))
      maps.push_back(&r);
  if (maps.empty()) return "";
  int complete = 0, good = 0;
  std::vector<double> ate, coverage, iou, time;
  for (const auto* m : maps) {
    complete += m->map_reason == "done" ? 1 : 0;
    good += m->coverage >= 0.95 && m->occupied_iou >= 0.85 ? 1 : 0;
    ate.push_back(m->map_ate_m);
    coverage.push_back(m->coverage);
    iou.push_back(m->occupied_iou);
    time.push_back(m->map_time_s);
  }
  std::string md = "\n## Full pipeline: the maps\n\nEach room mapped by exploring (`lightnav map`), then driven from its atlas.\n\n"
                   "| rooms | complete (exit 0) | coverage >= 0.95 and occupied IoU >= 0.85 | coverage (median) | occupied IoU (median) | "
                   "map ATE (cm, median) | map ATE (cm, max) | map time (s simulated, median) |\n|---|---|---|---|---|---|---|---|\n";
  const double maxAte = *std::max_element(ate.begin(), ate.end());
  md += "| " + std::to_string(maps.size()) + " | " + std::to_string(complete) + " | " + std::to_string(good) + " | " +
        fmt(median(coverage), 3) + " | " + fmt(median(iou), 3) + " | " + fmt(100 * median(ate), 2) + " | " + fmt(100 * maxAte, 2) +
        " | " + fmt(median(time), 0) + " |\n";
  if (maps.size() <= 60) {
    md += "\n| scenario | map | coverage | occupied IoU | map ATE (cm) | map time (s) |\n|---|---|---|---|---|---|\n";
    for (const auto* m : maps)
      md += "| " + m->scenario + " | " + m->map_reason + " | " + fmt(m->coverage, 3) + " | " + fmt(m->occupied_iou, 3) + " | " +
            fmt(100 * m->map_ate_m, 2) + " | " + fmt(m->map_time_s, 0) + " |\n";
  }
  md += "\n## Full pipeline: the runs by start\n\nscenario: the room's own start; drawn: free poses drawn from the room's seed.\n\n"
        "| start | success | collisions | collisions while moving | relocalisation error (cm, median) | relocalised | ATE (cm, median) | "
        "min clearance (m) |\n|---|---|---|---|---|---|---|---|\n";
  for (const bool drawn : {false, true}) {
    int n = 0, ok = 0, collisions = 0, whileMoving = 0, relocalised = 0;
    std::vector<double> reloc, runAte;
    double minClear = INFINITY;
    for (const auto& r : rows) {
      if (r.map_reason.empty() || (r.start != "scenario") != drawn) continue;
      ++n;
      ok += r.goal_reached ? 1 : 0;
      collisions += r.collisions;
      whileMoving += r.collisions_while_moving;
      if (std::isfinite(r.reloc_error_m)) reloc.push_back(r.reloc_error_m), ++relocalised;
      if (std::isfinite(r.ate_m)) runAte.push_back(r.ate_m);
      minClear = std::min(minClear, r.min_clearance_m);
    }
    if (n == 0) continue;
    md += std::string("| ") + (drawn ? "drawn" : "scenario") + " | " + std::to_string(ok) + "/" + std::to_string(n) + " | " +
          std::to_string(collisions) + " | " + std::to_string(whileMoving) + " | " + fmt(100 * median(reloc), 1) + " | " +
          std::to_string(relocalised) + "/" + std::to_string(n) + " | " + fmt(100 * median(runAte), 2) + " | " + fmt(minClear, 3) + " |\n";
  }
  return md;
}

}  // namespace

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t rank = std::size_t(std::ceil(p * double(v.size())));
  return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
}

std::string benchCsv(const std::vector<studies::BenchRow>& rows) {
  CsvTable t(kColumns);
  for (const auto& r : rows) {
    t.row().cell(double(r.job)).cell(r.scenario).cell(r.target).cell(r.planner).cell(double(r.repeat)).cell(r.goal_reached)
        .cell(r.reason).cell(double(r.collisions)).cell(double(r.collisions_while_moving)).cell(r.time_to_goal_s).cell(r.path_length_m).cell(double(r.omega_sign_changes))
        .cell(r.max_abs_omega).cell(r.rms_omega_rate).cell(r.min_clearance_m).cell(r.min_h).cell(r.shortest_path_m)
        .cell(r.start).cell(r.start_x_m).cell(r.start_y_m).cell(r.start_yaw_deg).cell(r.ate_m).cell(r.reloc_error_m).cell(r.map_reason).cell(r.coverage).cell(r.occupied_iou)
        .cell(r.map_ate_m).cell(r.map_time_s).cell(r.plan_time_ms);
  }
  return t.str();
}

std::vector<studies::BenchRow> parseBenchCsv(const std::string& text, const std::string& source) {
  const std::vector<CsvRecord> records = parseCsv(text, source);
  if (records.empty()) throw Error(source + ": empty file (expected a bench.csv header)");
  std::string header;
  for (std::size_t i = 0; i < kColumns.size(); ++i) header += (i ? "," : "") + kColumns[i];
  std::vector<std::string> got = records.front().fields;
  for (auto& name : got) name = trim(name);  // spaces around the names, a CRLF file's '\r'
  if (got != kColumns) throw Error(source + ":1: not a lightnav bench.csv header (expected " + header + ")");
  std::vector<studies::BenchRow> rows;
  for (std::size_t k = 1; k < records.size(); ++k) {
    const auto& f = records[k].fields;
    if (f.size() == 1 && trim(f[0]).empty()) continue;  // a blank line
    const std::string where = source + ":" + std::to_string(records[k].line) + ": ";
    if (f.size() != kColumns.size())
      throw Error(where + "expected " + std::to_string(kColumns.size()) + " fields, got " + std::to_string(f.size()));
    // Fields by column name (kColumns), so a column added to the file moves no other's read.
    const auto at = [&](const char* name) {
      const auto it = std::find(kColumns.begin(), kColumns.end(), name);
      if (it == kColumns.end()) throw Error(std::string("bench.csv: no column ") + name);  // a misspelt read
      return std::size_t(it - kColumns.begin());
    };
    const auto text = [&](const char* name) { return f[at(name)]; };
    const auto number = [&](const char* name) {
      const std::size_t i = at(name);
      if (trim(f[i]) == "nan") return std::nan("");
      const auto v = parseDouble(f[i]);
      if (!v) throw Error(where + kColumns[i] + ": '" + f[i] + "' is not a number");
      return *v;
    };
    const auto boolean = [&](const char* name) {
      const std::size_t i = at(name);
      if (f[i] != "true" && f[i] != "false") throw Error(where + kColumns[i] + ": '" + f[i] + "' is not true or false");
      return f[i] == "true";
    };
    studies::BenchRow r;
    r.job = std::size_t(number("job"));
    r.scenario = text("scenario");
    r.target = text("target");
    r.planner = text("planner");
    r.repeat = int(number("repeat"));
    r.goal_reached = boolean("goal_reached");
    r.reason = text("reason");
    r.collisions = int(number("collisions"));
    r.collisions_while_moving = int(number("collisions_while_moving"));
    r.time_to_goal_s = number("time_to_goal_s");
    r.path_length_m = number("path_length_m");
    r.omega_sign_changes = int(number("omega_sign_changes"));
    r.max_abs_omega = number("max_abs_omega");
    r.rms_omega_rate = number("rms_omega_rate");
    r.min_clearance_m = number("min_clearance_m");
    r.min_h = number("min_h");
    r.shortest_path_m = number("shortest_path_m");
    r.start = text("start");
    r.start_x_m = number("start_x_m");
    r.start_y_m = number("start_y_m");
    r.start_yaw_deg = number("start_yaw_deg");
    r.ate_m = number("ate_m");
    r.reloc_error_m = number("reloc_error_m");
    r.map_reason = text("map_reason");
    r.coverage = number("coverage");
    r.occupied_iou = number("occupied_iou");
    r.map_ate_m = number("map_ate_m");
    r.map_time_s = number("map_time_s");
    r.plan_time_ms = number("plan_time_ms");
    rows.push_back(r);
  }
  return rows;
}

std::string benchMarkdown(const std::vector<studies::BenchRow>& rows) {
  std::vector<std::string> planners, scenarios;
  for (const auto& r : rows) {
    if (std::find(planners.begin(), planners.end(), r.planner) == planners.end()) planners.push_back(r.planner);
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end()) scenarios.push_back(r.scenario);
  }
  std::string md = "# lightnav bench\n\n" + std::to_string(rows.size()) + " runs over " + std::to_string(scenarios.size()) +
                   " scenario(s). Success: goal reached without collision. Plan time: wall clock of the global plan.\n\n";
  md += "## Per planner\n\n| planner" + std::string(kHeader) + "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& p : planners) {
    std::vector<const studies::BenchRow*> g;
    for (const auto& r : rows)
      if (r.planner == p) g.push_back(&r);
    md += summaryLine(p, g);
  }
  // Per scenario, target and planner, when the study is small enough to read that way.
  std::map<std::string, std::vector<const studies::BenchRow*>> groups;
  std::vector<std::string> order;
  for (const auto& r : rows) {
    const std::string key = r.scenario + " | " + r.target + " | " + r.planner;
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  if (order.size() <= 60) {
    md += "\n## Per scenario, target and planner\n\n| scenario | target | planner" + std::string(kHeader) +
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& k : order) md += summaryLine(k, groups[k]);
  }
  return md + pipelineMarkdown(rows);
}

std::string compareFigure(const world::Scenario& scenario, const std::vector<std::string>& planners,
                          const std::vector<std::string>& targets, const std::vector<ComparePanel>& panels) {
  const double scale = std::clamp(420.0 / std::max(scenario.room.size_x, scenario.room.size_y), 2.0, 60.0);
  std::vector<cv::Mat> rowsImg;
  for (const auto& p : planners) {
    std::vector<cv::Mat> cols;
    for (const auto& t : targets) {
      TopView view(scenario, scale);
      view.showLegend(false);
      const ComparePanel* panel = nullptr;
      for (const auto& c : panels)
        if (c.planner == p && c.target == t) panel = &c;
      view.drawObstacles(scenario);
      if (panel) {
        const auto& r = panel->run;
        view.drawTitle(p + " -> " + t + ": " + (r.goal_reached ? "goal" : r.reason) + ", " + fmt(r.path_length_m, 2) + " m, " +
                       std::to_string(r.omega.sign_changes) + " osc.");
        view.drawCircles(r.srp_circles, {230, 140, 40}, "");
        std::vector<Vec2> driven;
        for (const auto& s : r.trajectory) driven.push_back(s.pose.position());
        view.drawPath(driven, {200, 30, 30}, 2, "");
        view.drawMarker(r.problem.start.position(), {20, 140, 20}, "");
        view.drawMarker(r.problem.goal, {170, 0, 170}, t);
      }
      const std::string png = view.encodePng();
      cols.push_back(cv::imdecode(std::vector<unsigned char>(png.begin(), png.end()), cv::IMREAD_COLOR));
    }
    cv::Mat row;
    cv::hconcat(cols, row);
    rowsImg.push_back(row);
  }
  cv::Mat all;
  cv::vconcat(rowsImg, all);
  std::vector<unsigned char> buf;
  cv::imencode(".png", all, buf);
  return std::string(buf.begin(), buf.end());
}

}  // namespace lightnav::report
