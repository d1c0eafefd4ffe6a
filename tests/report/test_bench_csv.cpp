// bench.csv through benchCsv and back through parseBenchCsv (what `lightnav bench-merge` reads): names
// and reasons with commas, quotes and newlines survive unchanged; malformed shards are a
// lightnav::Error naming the file and the line.
#include <gtest/gtest.h>

#include <cmath>

#include <string>
#include <vector>

#include "lightnav/common/error.h"
#include "lightnav/report/bench_report.h"

using namespace lightnav;
using namespace lightnav::report;

namespace {

studies::BenchRow row(std::size_t job, const std::string& scenario, const std::string& reason) {
  studies::BenchRow r;
  r.job = job;
  r.scenario = scenario;
  r.target = "t1";
  r.planner = "cbf";
  r.repeat = 2;
  r.goal_reached = job % 2 == 0;
  r.reason = reason;
  r.collisions = 3;
  r.collisions_while_moving = 2;
  r.time_to_goal_s = 12.5;
  r.path_length_m = 3.25;
  r.omega_sign_changes = 4;
  r.max_abs_omega = 0.75;
  r.rms_omega_rate = 0.125;
  r.min_clearance_m = 0.0625;
  r.min_h = -0.5;
  r.plan_time_ms = 1.5;
  r.shortest_path_m = job % 3 == 0 ? std::nan("") : 3.125;  // NaN: no exact path
  if (job % 2 == 1) {  // a full-pipeline row: drawn start, the tracker's and the map's columns
    r.start = "drawn" + std::to_string(job);
    r.start_x_m = -1.25;
    r.start_y_m = 2.5;
    r.start_yaw_deg = 71.25;
    r.ate_m = 0.015625;
    r.reloc_error_m = 0.03125;
    r.map_reason = "incomplete, \"lost\"";
    r.coverage = 0.875;
    r.occupied_iou = 0.9375;
    r.map_ate_m = 0.0078125;
    r.map_time_s = 412.5;
  }
  return r;
}

void expectSameRows(const std::vector<studies::BenchRow>& a, const std::vector<studies::BenchRow>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].job, b[i].job);
    EXPECT_EQ(a[i].scenario, b[i].scenario);
    EXPECT_EQ(a[i].target, b[i].target);
    EXPECT_EQ(a[i].planner, b[i].planner);
    EXPECT_EQ(a[i].repeat, b[i].repeat);
    EXPECT_EQ(a[i].goal_reached, b[i].goal_reached);
    EXPECT_EQ(a[i].reason, b[i].reason);
    EXPECT_EQ(a[i].collisions, b[i].collisions);
    EXPECT_EQ(a[i].collisions_while_moving, b[i].collisions_while_moving);
    EXPECT_EQ(a[i].time_to_goal_s, b[i].time_to_goal_s);
    EXPECT_EQ(a[i].path_length_m, b[i].path_length_m);
    EXPECT_EQ(a[i].omega_sign_changes, b[i].omega_sign_changes);
    EXPECT_EQ(a[i].max_abs_omega, b[i].max_abs_omega);
    EXPECT_EQ(a[i].rms_omega_rate, b[i].rms_omega_rate);
    EXPECT_EQ(a[i].min_clearance_m, b[i].min_clearance_m);
    EXPECT_EQ(a[i].min_h, b[i].min_h);
    EXPECT_EQ(a[i].plan_time_ms, b[i].plan_time_ms);
    const auto same = [](double x, double y) { return x == y || (std::isnan(x) && std::isnan(y)); };
    EXPECT_TRUE(same(a[i].shortest_path_m, b[i].shortest_path_m));
    EXPECT_EQ(a[i].start, b[i].start);
    EXPECT_EQ(a[i].map_reason, b[i].map_reason);
    for (auto field : {&studies::BenchRow::start_x_m, &studies::BenchRow::start_y_m, &studies::BenchRow::start_yaw_deg,
                       &studies::BenchRow::ate_m, &studies::BenchRow::reloc_error_m, &studies::BenchRow::coverage,
                       &studies::BenchRow::occupied_iou, &studies::BenchRow::map_ate_m, &studies::BenchRow::map_time_s})
      EXPECT_TRUE(same(a[i].*field, b[i].*field)) << i;
  }
}

std::string errorOf(const std::string& text) {
  try {
    parseBenchCsv(text, "shard/bench.csv");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(BenchCsv, NamesAndReasonsWithCommasAndQuotesSurviveTheRoundTrip) {
  const std::vector<studies::BenchRow> rows = {
      row(0, "lab, \"west\" wing", "collision at (1.5, 2), \"wall\""),
      row(1, "plain", "stuck: \"no path\",\nthen gave up"),  // a newline: the record spans two lines
      row(2, " spaced ", ""),
  };
  const std::string csv = benchCsv(rows);
  expectSameRows(parseBenchCsv(csv, "bench.csv"), rows);
  // bench-merge writes what it read: the merged file is byte for byte the shard.
  EXPECT_EQ(benchCsv(parseBenchCsv(csv, "bench.csv")), csv);
}

TEST(BenchCsv, MalformedShardsNameTheFileAndLine) {
  const std::string csv = benchCsv({row(0, "a", "b"), row(1, "c", "d")});
  const std::string header = csv.substr(0, csv.find('\n') + 1);
  const std::string second = csv.substr(header.size());
  // One field too many on line 3 (an unquoted comma, as a hand edit would leave).
  std::string extra = csv;
  extra.insert(extra.rfind(",cbf,"), ",x");
  EXPECT_EQ(errorOf(extra), "shard/bench.csv:3: expected 29 fields, got 30");
  EXPECT_EQ(errorOf(header + "0,a,t1\n"), "shard/bench.csv:2: expected 29 fields, got 3");
  EXPECT_EQ(errorOf(header + second + "2,\"open,t1,cbf\n"),
            "shard/bench.csv:4: field 2: the quote opened here is never closed");
  EXPECT_EQ(errorOf(""), "shard/bench.csv: empty file (expected a bench.csv header)");
  EXPECT_EQ(errorOf("job,scenario\n").rfind("shard/bench.csv:1: not a lightnav bench.csv header", 0), 0u);
  // Blank lines and a CRLF file still read.
  std::string crlf;
  for (char c : csv) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(parseBenchCsv(crlf + "\r\n\n", "bench.csv").size(), 2u);
}
