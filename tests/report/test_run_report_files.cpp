// The run folder with the report files: exactly the documented files (no temporary left behind), and
// the same seed gives the same timeseries.png bytes and the same report.html but for the timing rows.
#include <gtest/gtest.h>

#include <dirent.h>

#include <regex>
#include <set>

#include "cli_runner.h"

using namespace lightnav::testutil;

namespace {

const std::string kRoom = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";

std::set<std::string> filesIn(const std::string& dir) {
  std::set<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d))
      if (std::string(e->d_name) != "." && std::string(e->d_name) != "..") names.insert(e->d_name);
    ::closedir(d);
  }
  return names;
}

// report.html without the rows of the wall-clock fields (the only ones allowed to differ).
std::string withoutTimingRows(const std::string& html) {
  return std::regex_replace(html, std::regex("<tr id=\"metric-(plan_time_ms|wall_time_s|real_time_factor)\">[^\n]*\n"), "");
}

}  // namespace

TEST(RunReportFiles, FolderHoldsTheDocumentedFilesOnly) {
  const std::string dir = scratchDir("report_files") + "/run";
  ASSERT_EQ(runLightnav("run " + kRoom + " --target t0 --out " + dir).exit_code, 0);
  EXPECT_EQ(filesIn(dir), (std::set<std::string>{"metrics.json", "plan.csv", "report.html", "settings.ini", "timeseries.png",
                                                 "trajectory.csv", "trajectory.png"}));
  EXPECT_EQ(readFile(dir + "/timeseries.png").substr(1, 3), "PNG");
  const std::string html = readFile(dir + "/report.html");
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("</html>"), std::string::npos);
}

TEST(RunReportFiles, SameSeedSameFigureAndReport) {
  const std::string dir = scratchDir("report_determinism");
  for (const char* sub : {"a", "b"})
    ASSERT_EQ(runLightnav("run " + kRoom + " --target t3 --seed 5 --out " + dir + "/" + sub).exit_code, 0);
  EXPECT_EQ(readFile(dir + "/a/timeseries.png"), readFile(dir + "/b/timeseries.png"));
  EXPECT_EQ(readFile(dir + "/a/trajectory.png"), readFile(dir + "/b/trajectory.png"));
  const std::string a = readFile(dir + "/a/report.html");
  const std::string stripped = withoutTimingRows(a);
  EXPECT_LT(stripped.size(), a.size());  // the timing rows were there and are gone
  EXPECT_EQ(stripped.find("metric-wall_time_s"), std::string::npos);
  EXPECT_EQ(stripped, withoutTimingRows(readFile(dir + "/b/report.html")));
}
