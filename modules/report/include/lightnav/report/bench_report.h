#pragma once
// The comparison study's outputs: bench.csv (one row per job), bench.md (summary tables with
// success, collisions, path length, oscillation, smoothness, clearance and plan-time statistics) and
// compare.png (the paper's Fig. 10: one panel per planner and target, same scale).
#include <string>
#include <vector>

#include "lightnav/studies/bench_runner.h"
#include "lightnav/world/scenario.h"

namespace lightnav::report {

std::string benchCsv(const std::vector<studies::BenchRow>& rows);
// Parses a bench.csv written by benchCsv; throws lightnav::Error naming `source` and the line.
std::vector<studies::BenchRow> parseBenchCsv(const std::string& text, const std::string& source);

// Median and 90th percentile (nearest rank) of a sample; NaN when empty.
double percentile(std::vector<double> values, double p);

std::string benchMarkdown(const std::vector<studies::BenchRow>& rows);

// One panel per (planner, target) of one scenario: rows are planners, columns targets.
struct ComparePanel {
  std::string planner, target;
  rig::RunResult run;
};
std::string compareFigure(const world::Scenario& scenario, const std::vector<std::string>& planners,
                          const std::vector<std::string>& targets, const std::vector<ComparePanel>& panels);

}  // namespace lightnav::report
