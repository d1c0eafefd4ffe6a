// lightnav bench: the comparison study over scenarios x starts x targets x planners x repeats,
// optionally on generated random rooms and split into shards, and with --pipeline full the whole
// camera-only system (each room mapped by exploring first, then driven from its atlas); and
// bench-merge, which joins shard outputs.
#include <algorithm>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "cli_args.h"
#include "commands.h"
#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/studies/bench_runner.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/report/bench_report.h"
#include "lightnav/report/html_report.h"
#include "lightnav/world/scenario_writer.h"
#include "map_making.h"
#include "output_dir.h"
#include "progress_bar.h"
#include "random_rooms_args.h"
#include "scenario_args.h"

namespace lightnav::cli {
namespace {

studies::Shard parseShard(const std::string& s) {
  const auto slash = s.find('/');
  const auto i = slash == std::string::npos ? std::nullopt : parseInteger(s.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : parseInteger(s.substr(slash + 1));
  if (!i || !n || *n < 1 || *i < 0 || *i >= *n)
    throw Error("bench: --shard " + s + ": malformed (expected i/N with 0 <= i < N, e.g. 0/4)");
  return {int(*i), int(*n)};
}

// The full pipeline drives on the tracker's pose with the TEB, in the room's atlas; --set may change
// that (e.g. run.localization=truth to see the map's share of the failures alone).
const std::vector<std::string> kFullPipelineSettings = {"run.localization=vslam", "run.local_planner=teb"};

std::vector<std::string> selectPlanners(const Args& args, bool fullPipeline) {
  const auto names = planning::plannerNames();
  const auto list = commaList(args.value("planners").value_or(fullPipeline ? "cbf" : ""));
  if (list.empty()) return names;
  for (const auto& p : list) {
    if (std::find(names.begin(), names.end(), p) == names.end()) {
      std::string all;
      for (const auto& n : names) all += (all.empty() ? "" : ",") + n;
      throw Error("bench: --planners " + p + ": not available" + didYouMeanHint(p, names) + " (expected a list of " + all + ")");
    }
  }
  return list;
}

bool parsePipeline(const Args& args) {
  const std::string p = args.value("pipeline").value_or("plan");
  if (p != "plan" && p != "full") throw Error("bench: --pipeline " + p + ": expected plan or full");
  return p == "full";
}

int parseStarts(const Args& args, bool fullPipeline) {
  if (!args.has("starts")) return fullPipeline ? 1 : 0;
  const std::string text = args.value("starts").value_or("");
  const auto k = parseInteger(text);
  if (!k || *k < 0 || *k > 1000) throw Error("bench: --starts " + text + ": expected a whole number from 0 to 1000");
  return int(*k);
}

// The full pipeline's map of each scenario, made on first use: `lightnav map` into DIR/maps/NAME.
class PipelineMaps {
 public:
  PipelineMaps(const std::vector<world::Scenario>& scenarios, const std::string& out) : scenarios_(scenarios), out_(out) {
    for (const auto& s : scenarios) plans_.push_back(planMap(s));  // bad [mapping] input before anything runs
  }
  const studies::BenchMap& of(std::size_t scenario) {
    auto it = maps_.find(scenario);
    if (it != maps_.end()) return it->second;
    const world::Scenario& s = scenarios_[scenario];
    studies::BenchMap m;
    m.dir = joinPath(out_, "maps/" + s.name);
    const MadeMap made = makeMap(s, plans_[scenario], m.dir);
    m.reason = made.drive.reason;
    m.coverage = made.map.evaluation.coverage;
    m.occupied_iou = made.map.evaluation.occupied_iou;
    m.map_ate_m = made.drive.map_ate_rmse_m;
    m.map_time_s = made.drive.sim_time_s;
    std::cerr << "lightnav: bench: " << s.name << " mapped: " << m.reason << ", coverage " << formatNumber(m.coverage)
              << ", occupied IoU " << formatNumber(m.occupied_iou) << " -> " << m.dir << "\n";
    return maps_.emplace(scenario, m).first->second;
  }

 private:
  const std::vector<world::Scenario>& scenarios_;
  std::string out_;
  std::vector<MapPlan> plans_;
  std::map<std::size_t, studies::BenchMap> maps_;
};

}  // namespace

int benchCommand(const std::vector<std::string>& argv) {
  std::vector<OptionSpec> specs = {
      {"planners", true, false, "comma-separated planners (default: all registered)"},
      {"targets", true, false, "'all' (default) or comma-separated target names"},
      {"repeat", true, false, "N runs of each job, for timing statistics (default 1)"},
      {"pipeline", true, false, "plan (default): drive on the scenario's map; full: map each room by exploring first "
                                "(DIR/maps/NAME), then drive from its atlas on the tracker's pose with the TEB"},
      {"starts", true, false, "K free starts drawn per scenario from its seed, driven besides its own start "
                              "(default 0; with --pipeline full 1)"},
      {"shard", true, false, "i/N: run only jobs with job % N == i (merge with bench-merge)"},
      {"out", true, false, "DIR for bench.csv, bench.md, compare.png, report.html (default runs/bench)"},
      {"set", true, true, "SECTION.KEY=VALUE applied to every scenario (repeatable)"},
      {"sweep", true, true, "SECTION.KEY=V1,V2,...: every scenario once per value, named NAME@SECTION.KEY=V "
                            "(repeatable: every combination)"},
      {"help", false, false, "show this help"},
  };
  for (const auto& s : randomRoomOptionSpecs()) specs.push_back(s);
  const Args args(argv, "bench", specs);
  if (args.has("help")) {
    std::cout << "usage: lightnav bench [SCENARIO.ini...] [options]\n"
                 "Runs every scenario x target x planner x repeat and writes bench.csv (one row per run),\n"
                 "bench.md (summary: success, collisions, path length, oscillation, smoothness, clearance,\n"
                 "median and p90 plan time), compare.png (one panel per planner and target of the first\n"
                 "scenario) and report.html (bench.md's tables and compare.png on one self-contained page).\n"
                 "--random N adds N generated rooms (their INI files go to DIR/scenarios/).\n"
                 "--pipeline full runs the whole camera-only system: each room is mapped by exploring (lightnav map,\n"
                 "into DIR/maps/NAME), then every target is driven from its start and from --starts drawn free poses,\n"
                 "the car relocalising in the room's atlas (run.localization=vslam, run.local_planner=teb, planners\n"
                 "cbf unless --set / --planners say otherwise); bench.csv adds the map's columns (coverage, occupied\n"
                 "IoU, map ATE, map time) and the run's (relocalisation error, ATE). --shard i/N then splits by room.\n\n"
              << optionsHelp(specs);
    return 0;
  }
  const auto repeats = parseInteger(args.value("repeat").value_or("1"));
  if (!repeats || *repeats < 1 || *repeats > 100000) throw Error("bench: --repeat " + args.value("repeat").value_or("") + ": expected a whole number >= 1");
  const studies::Shard shard = parseShard(args.value("shard").value_or("0/1"));
  const bool fullPipeline = parsePipeline(args);
  const int drawnStarts = parseStarts(args, fullPipeline);
  const std::vector<std::string> planners = selectPlanners(args, fullPipeline);
  const std::vector<std::string> targets = commaList(args.value("targets").value_or("all"));
  const std::string out = args.value("out").value_or("runs/bench");
  checkOutputDirUsable(out);

  std::vector<world::Scenario> scenarios;
  for (const auto& path : args.positional()) scenarios.push_back(loadScenarioFromArgs(path, args, /*shorthands=*/false));
  std::vector<world::Scenario> generated = randomRoomsFromArgs(args, "bench");
  for (auto& g : generated) g = withOverrides(g, args);
  scenarios.insert(scenarios.end(), generated.begin(), generated.end());
  std::vector<world::Scenario> swept;
  for (const auto& s : scenarios)
    for (auto& v : sweepVariants(s, args, "bench")) swept.push_back(std::move(v));
  scenarios = std::move(swept);
  if (scenarios.empty()) throw Error("bench: no scenario (expected SCENARIO.ini files and/or --random N)");
  if (fullPipeline) {
    std::vector<std::string> settings = kFullPipelineSettings;
    for (const auto& o : args.values("set")) settings.push_back(o);
    for (auto& s : scenarios) s = withSettings(s, settings);
  }
  const auto jobs = studies::benchJobs(scenarios, planners, targets, int(*repeats), drawnStarts);
  std::optional<PipelineMaps> maps;
  if (fullPipeline) maps.emplace(scenarios, out);

  std::vector<studies::BenchJob> mine;
  for (const auto& j : jobs)
    if (shard.owns(j, fullPipeline)) mine.push_back(j);
  std::vector<studies::BenchRow> rows;
  std::vector<report::ComparePanel> panels;
  {
    ProgressBar bar(mine.size());
    for (std::size_t k = 0; k < mine.size(); ++k) {
      const auto& j = mine[k];
      const std::string& name = scenarios[j.scenario].name;
      rig::RunOptions options;
      const studies::BenchMap* map = nullptr;
      if (maps) {
        bar.update(k, "mapping " + name);
        map = &maps->of(j.scenario);
        options.map_dir = map->dir;
      }
      bar.update(k, name + " " + studies::startName(j.start) + " " + j.target + " " + j.planner);
      rig::RunResult r = studies::runBenchJob(scenarios[j.scenario], j, options);
      rows.push_back(studies::benchRow(j, scenarios[j.scenario], r, map));
      if (j.scenario == 0 && j.start == 0 && j.repeat == 0) panels.push_back({j.planner, j.target, std::move(r)});
    }
    bar.update(mine.size(), "done");
  }

  makeDirectories(out);
  if (!generated.empty()) {
    makeDirectories(joinPath(out, "scenarios"));
    for (const auto& s : generated) writeFileAtomically(joinPath(out, "scenarios/" + s.name + ".ini"), world::scenarioToIni(s));
  }
  std::vector<report::HtmlFigure> figures;
  if (shard.count == 1 && !panels.empty()) {
    std::vector<std::string> firstTargets;
    for (const auto& p : panels)
      if (std::find(firstTargets.begin(), firstTargets.end(), p.target) == firstTargets.end()) firstTargets.push_back(p.target);
    if (firstTargets.size() <= 8) {
      figures.push_back({"compare.png", "one panel per planner (rows) and target (columns) of " + scenarios[0].name + " (the paper's Fig. 10)",
                         report::compareFigure(scenarios[0], planners, firstTargets, panels)});
      writeFileAtomically(joinPath(out, "compare.png"), figures.back().png);
    }
  }
  const std::string md = report::benchMarkdown(rows);
  writeFileAtomically(joinPath(out, "bench.md"), md);
  writeFileAtomically(joinPath(out, "report.html"), report::benchReportHtml(md, figures));
  writeFileAtomically(joinPath(out, "bench.csv"), report::benchCsv(rows));
  int ok = 0;
  for (const auto& r : rows) ok += r.goal_reached ? 1 : 0;
  std::cerr << "lightnav: bench: " << rows.size() << " runs (shard " << shard.index << "/" << shard.count << " of " << jobs.size()
            << " jobs), " << ok << " reached the goal -> " << out << "\n";
  return 0;
}

int benchMergeCommand(const std::vector<std::string>& argv) {
  const std::vector<OptionSpec> specs = {
      {"out", true, false, "DIR for the merged bench.csv, bench.md and report.html (required)"},
      {"help", false, false, "show this help"},
  };
  const Args args(argv, "bench-merge", specs);
  if (args.has("help")) {
    std::cout << "usage: lightnav bench-merge SHARD_DIR... --out DIR\n"
                 "Joins the bench.csv of each shard (lightnav bench --shard i/N) into one, in job order,\n"
                 "and writes its bench.md and report.html. Every job must appear exactly once.\n\n"
              << optionsHelp(specs);
    return 0;
  }
  if (args.positional().empty()) throw Error("bench-merge: expected one or more shard folders");
  const auto out = args.value("out");
  if (!out) throw Error("bench-merge: --out DIR is required");
  checkOutputDirUsable(*out);
  std::vector<studies::BenchRow> rows;
  for (const auto& dir : args.positional()) {
    const std::string path = joinPath(dir, "bench.csv");
    const auto part = report::parseBenchCsv(readWholeFile(path), path);
    rows.insert(rows.end(), part.begin(), part.end());
  }
  std::sort(rows.begin(), rows.end(), [](const studies::BenchRow& a, const studies::BenchRow& b) { return a.job < b.job; });
  for (std::size_t i = 1; i < rows.size(); ++i)
    if (rows[i].job == rows[i - 1].job) throw Error("bench-merge: job " + std::to_string(rows[i].job) + " appears in more than one shard");
  makeDirectories(*out);
  const std::string md = report::benchMarkdown(rows);
  writeFileAtomically(joinPath(*out, "bench.md"), md);
  writeFileAtomically(joinPath(*out, "report.html"), report::benchReportHtml(md, {}));
  writeFileAtomically(joinPath(*out, "bench.csv"), report::benchCsv(rows));
  std::cerr << "lightnav: bench-merge: " << rows.size() << " rows from " << args.positional().size() << " shard(s) -> " << *out << "\n";
  return 0;
}

}  // namespace lightnav::cli
