// The report's replay as a browser plays it: a short vslam + TEB run (so the car has an estimated
// pose beside the true one, and a band), its report.html rendered by headless Chromium with the
// slider moved by the page's `t` query parameter (which sets the range input's value and dispatches
// its input event, as a user's drag does). The canvas's hook attributes must name the trajectory.csv
// row nearest that time (the replay samples every 0.1 s: at most 0.05 s away) and its estimated pose
// (rounded to 1 mm / 1 mrad). The run is recorded, so the replay shows the camera: the frame beside
// the canvas must be the last quarter-second thumbnail at or before the drawn time (groundtruth.txt
// lists every recorded frame's time), decoded at its size. Skipped, with a message, when chromium
// is not installed.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include "cli_runner.h"
#include "headless_chromium.h"
#include "lightnav/common/csv_reader.h"

using namespace lightnav::testutil;

namespace {

// The data-* attributes of the element whose opening tag is `<TAG id="ID"` in a dumped DOM (empty
// when there is none): the replay canvas's and its camera frame's test hooks.
std::map<std::string, std::string> hookOf(const std::string& dom, const std::string& tag, const std::string& id) {
  std::map<std::string, std::string> attrs;
  std::smatch open;
  if (!std::regex_search(dom, open, std::regex("<" + tag + " id=\"" + id + "\"[^>]*>"))) return attrs;
  const std::string text = open[0].str();
  const std::regex attr("data-([a-z]+)=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), attr); it != std::sregex_iterator(); ++it)
    attrs[(*it)[1].str()] = (*it)[2].str();
  return attrs;
}

// The recorded frames' simulated times: groundtruth.txt's first column less the first row's (the
// log's clock starts at an arbitrary epoch, simulated time at 0 with the first frame).
std::vector<double> frameTimes(const std::string& path) {
  std::vector<double> times;
  std::istringstream in(readFile(path));
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') times.push_back(std::stod(line));
  for (std::size_t i = times.size(); i-- > 0;) times[i] -= times.front();
  return times;
}

// trajectory.csv as columns by name.
std::map<std::string, std::vector<double>> csvColumns(const std::string& path) {
  const auto records = lightnav::parseCsv(readFile(path), path);
  std::map<std::string, std::vector<double>> columns;
  for (std::size_t r = 1; r < records.size(); ++r)
    for (std::size_t c = 0; c < records[0].fields.size(); ++c) columns[records[0].fields[c]].push_back(std::stod(records[r].fields[c]));
  return columns;
}

// The row whose time is `t` (to the replay's 1 ms), or -1.
int rowAt(const std::vector<double>& times, double t) {
  for (std::size_t i = 0; i < times.size(); ++i)
    if (std::abs(times[i] - t) < 6e-4) return int(i);
  return -1;
}

class ReportReplay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!chromiumInstalled()) return;
    work_ = scratchDir("report_replay");
    // 4 s of simulated time do not reach t1: a timeout (exit 3), the run's files written all the same.
    const CliResult r = runLightnav("run " + std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini --target t1 "
                                    "--localization vslam --local-planner teb --set run.max_time=4 --record --out " + work_ + "/run");
    ASSERT_EQ(r.exit_code, 3) << r.err;
    trajectory_ = csvColumns(work_ + "/run/trajectory.csv");
    frame_times_ = frameTimes(work_ + "/run/groundtruth.txt");
  }
  // The hook after loading the report with `query`, and the trajectory row it names (-1: none).
  std::map<std::string, std::string> hookAfter(const std::string& query, int* row) {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const std::string sub = scratchDir("report_replay_" + test + std::to_string(doms_++));
    const std::string dom = renderedDom(work_ + "/run/report.html", sub, query);
    auto hook = hookOf(dom, "canvas", "replay-canvas");
    frame_ = hookOf(dom, "img", "replay-frame");
    *row = hook.count("time") ? rowAt(trajectory_.at("t"), std::stod(hook["time"])) : -1;
    return hook;
  }
  void expectEstimateOfRow(std::map<std::string, std::string>& hook, int row) {
    ASSERT_GE(row, 0) << "data-time " << hook["time"] << " is no trajectory.csv row";
    EXPECT_EQ(hook["pose"], "estimate");
    EXPECT_NEAR(std::stod(hook["x"]), trajectory_.at("est_x")[row], 6e-4);
    EXPECT_NEAR(std::stod(hook["y"]), trajectory_.at("est_y")[row], 6e-4);
    EXPECT_NEAR(std::stod(hook["yaw"]), trajectory_.at("est_theta")[row], 6e-4);
  }
  static std::string work_;
  static std::map<std::string, std::vector<double>> trajectory_;
  static std::vector<double> frame_times_;
  std::map<std::string, std::string> frame_;  // the camera frame's hook after the last hookAfter
  int doms_ = 0;
};
std::string ReportReplay::work_;
std::map<std::string, std::vector<double>> ReportReplay::trajectory_;
std::vector<double> ReportReplay::frame_times_;

}  // namespace

TEST_F(ReportReplay, SliderAtATimeDrawsTheEstimatedPoseOfTheNearestSample) {
  SKIP_WITHOUT_CHROMIUM();
  for (const double t : {1.0, 2.46}) {
    int row = -1;
    auto hook = hookAfter("?t=" + std::to_string(t), &row);
    ASSERT_FALSE(hook.empty()) << "no replay canvas";
    EXPECT_LE(std::abs(std::stod(hook["time"]) - t), 0.05 + 1e-9) << "at t = " << t;
    expectEstimateOfRow(hook, row);
  }
}

TEST_F(ReportReplay, SliderKeepsItsOwnRangeAndDefault) {
  SKIP_WITHOUT_CHROMIUM();
  const std::vector<double>& times = trajectory_.at("t");
  int row = -1;
  // Beyond the end the range input clamps its value to its max: the run's last row.
  auto end = hookAfter("?t=1000", &row);
  EXPECT_EQ(row, int(times.size()) - 1);
  expectEstimateOfRow(end, row);
  // Not a number: the range input falls back to its default value, the middle of its range (what
  // only the input element does, so the query went through it).
  auto middle = hookAfter("?t=later", &row);
  EXPECT_LE(std::abs(std::stod(middle["time"]) - (times.front() + times.back()) / 2), 0.05 + 1e-9);
  expectEstimateOfRow(middle, row);
  // No query: the replay starts at the first row.
  auto start = hookAfter("", &row);
  EXPECT_EQ(row, 0);
}

TEST_F(ReportReplay, TheCameraFrameShownIsTheLastQuarterSecondThumbnailAtOrBeforeTheTime) {
  SKIP_WITHOUT_CHROMIUM();
  ASSERT_GT(frame_times_.size(), 20u) << "groundtruth.txt lists too few frames";
  // The thumbnails: the first recorded frame at or after each multiple of 0.25 s.
  std::vector<double> kept;
  for (double t : frame_times_)
    if (kept.empty() || std::floor(t / 0.25 + 1e-6) > std::floor(kept.back() / 0.25 + 1e-6)) kept.push_back(t);
  // 1.2 and 2.2: just before a thumbnail time, where the nearest thumbnail would be the next one.
  for (const double t : {0.0, 1.2, 2.2, 3.05}) {
    int row = -1;
    auto hook = hookAfter("?t=" + std::to_string(t), &row);
    ASSERT_GE(row, 0);
    const double drawn = std::stod(hook["time"]);
    double expected = kept.front();
    for (double k : kept)
      if (k <= drawn + 1e-9) expected = k;
    ASSERT_TRUE(frame_.count("time")) << "no camera frame shown at t = " << t;
    EXPECT_NEAR(std::stod(frame_["time"]), expected, 6e-4) << "at t = " << t << " (drawn " << drawn << ")";
    EXPECT_EQ(frame_["decoded"], "96x72") << "the thumbnail did not decode at t = " << t;
  }
}
