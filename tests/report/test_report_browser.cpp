// report.html as a browser sees it: a short `lightnav run` and a one-job `lightnav bench`, each page
// rendered by headless Chromium (--dump-dom, after the load event): every figure decoded (the
// footer's "figures: N of M loaded", from naturalWidth) and the metrics table shows the run's
// outcome. A page with a damaged figure must be reported as such, so the check can fail. Skipped,
// with a message, when chromium is not installed (scripts/setup.sh installs it).
#include <gtest/gtest.h>

#include <regex>

#include "cli_runner.h"
#include "headless_chromium.h"

using namespace lightnav::testutil;

namespace {

const std::string kRoom = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";

std::string figuresStatus(const std::string& dom) {
  std::smatch m;
  return std::regex_search(dom, m, std::regex("<p id=\"figures-status\">([^<]*)</p>")) ? m[1].str() : "(no footer)";
}

// The value cell of one metrics-table row.
std::string metricCell(const std::string& dom, const std::string& key) {
  std::smatch m;
  const std::regex row("<tr id=\"metric-" + key + "\"><td>" + key + "</td><td class=\"value\">([^<]*)</td>");
  return std::regex_search(dom, m, row) ? m[1].str() : "(no row)";
}

// A copy of `page` whose second embedded image has its PNG signature destroyed.
std::string withDamagedSecondFigure(const std::string& page, const std::string& work) {
  std::string html = readFile(page);
  const std::string marker = "data:image/png;base64,";
  const auto first = html.find(marker);
  const auto second = html.find(marker, first + 1);
  EXPECT_NE(second, std::string::npos);
  if (second != std::string::npos) html.replace(second + marker.size(), 8, "AAAAAAAA");
  const std::string path = work + "/damaged.html";
  FILE* f = std::fopen(path.c_str(), "wb");
  std::fwrite(html.data(), 1, html.size(), f);
  std::fclose(f);
  return path;
}

}  // namespace

TEST(ReportBrowser, RunReportShowsBothFiguresAndTheOutcome) {
  SKIP_WITHOUT_CHROMIUM();
  const std::string work = scratchDir("report_browser_run");
  const CliResult r = runLightnav("run " + kRoom + " --target t1 --out " + work + "/run");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto metrics = readFlatJson(work + "/run/metrics.json");
  ASSERT_EQ(metrics.at("goal_reached"), "true");

  const std::string dom = renderedDom(work + "/run/report.html", work);
  EXPECT_EQ(figuresStatus(dom), "figures: 2 of 2 loaded");
  EXPECT_EQ(metricCell(dom, "goal_reached"), "true");
  EXPECT_EQ(metricCell(dom, "reason"), "goal");
  EXPECT_EQ(metricCell(dom, "target"), "t1");
  EXPECT_EQ(metricCell(dom, "collisions"), metrics.at("collisions"));
  EXPECT_NE(dom.find("<img id=\"timeseries.png\""), std::string::npos);
}

TEST(ReportBrowser, FailedRunWithADamagedFigureIsReportedAsSuch) {
  SKIP_WITHOUT_CHROMIUM();
  const std::string work = scratchDir("report_browser_timeout");
  // 3 s of simulated time is not enough to reach t1: the run ends with a timeout (exit 3).
  const CliResult r = runLightnav("run " + kRoom + " --target t1 --set run.max_time=3 --out " + work + "/run");
  ASSERT_EQ(r.exit_code, 3) << r.err;

  const std::string dom = renderedDom(withDamagedSecondFigure(work + "/run/report.html", work), work);
  EXPECT_EQ(figuresStatus(dom), "figures: 1 of 2 loaded");
  EXPECT_EQ(metricCell(dom, "goal_reached"), "false");
  EXPECT_EQ(metricCell(dom, "reason"), "timeout");
  EXPECT_NE(dom.find("max_time = 3\n"), std::string::npos);  // the parameters show the override
}

TEST(ReportBrowser, BenchReportShowsItsTableAndTheComparisonFigure) {
  SKIP_WITHOUT_CHROMIUM();
  const std::string work = scratchDir("report_browser_bench");
  const CliResult r = runLightnav("bench " + kRoom + " --planners cbf,apf --targets t0 --out " + work + "/bench");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  const std::string dom = renderedDom(work + "/bench/report.html", work);
  EXPECT_EQ(figuresStatus(dom), "figures: 1 of 1 loaded");
  EXPECT_NE(dom.find("<img id=\"compare.png\""), std::string::npos);
  EXPECT_NE(dom.find("<tr><td>paper_room</td><td>t0</td><td>cbf</td><td>1/1</td><td>0</td>"), std::string::npos) << dom;
  EXPECT_NE(dom.find("<tr><td>paper_room</td><td>t0</td><td>apf</td>"), std::string::npos);
}
