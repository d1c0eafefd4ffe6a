// The replay's data as the report embeds it: which trajectory rows it samples (the first of each
// 0.1 s bin, and the last), rounding to 1 mm / 1 mrad, a moving obstacle's centre at each replay
// time, the band of each time's bin, nulls where vslam had no estimate; the same bytes for the same
// run; a recorded run's camera thumbnails as JPEGs that decode to their size and colour; and the
// size of a 60 s vslam + TEB report (the real figures included) below 5 MB.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "lightnav/common/config.h"
#include "lightnav/common/period_bins.h"
#include "lightnav/report/html_report.h"
#include "lightnav/report/replay.h"
#include "lightnav/report/run_outputs.h"
#include "lightnav/report/time_series_figure.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;
using namespace lightnav::report;

namespace {

world::Scenario roomWithAMover() {
  const std::string ini =
      "[scenario]\nname = replay_room\n"
      "[room]\nsize = 8 6\n"
      "[car]\nstart = -3 -2 0\n"
      "[obstacle.box]\nshape = box\ncenter = 1 1\nsize = 0.5 0.4 0.8\nyaw_deg = 30\n"
      "[obstacle.shuttle]\nshape = cylinder\nsize = 0.3 0.3 0.8\npath = 0 -1 2 -1\nspeed = 0.5\n"
      "[target.t1]\npose = 3 2\n";
  return world::scenarioFromConfig(Config::fromText(ini, "replay_room.ini"));
}

// `seconds` of a vslam + TEB run at `rate_hz`: the car drives along a wave, the estimate a little off,
// a 40-pose band every 0.1 s, a global plan of 0.05 s steps.
rig::RunResult syntheticRun(double seconds, double rate_hz) {
  rig::RunResult r;
  r.scenario = "replay_room";
  r.target = "t1";
  r.planner = "cbf";
  r.localization = "vslam";
  r.local_planner = "teb";
  r.reason = "goal";
  r.problem.start = {-3, -2, 0};
  r.problem.goal = {3, 2};
  const int cycles = int(seconds * rate_hz);
  for (int i = 0; i <= cycles; ++i) {
    const double t = i / rate_hz, x = -3 + 6 * t / seconds, y = -2 + 0.7 * std::sin(t);
    nav::RunSample s{t, {x, y, 0.7 * std::cos(t)}, 0.3, 0.1, 0.2, 0.3, true, {x + 0.0123456, y - 0.0111111, 0.7 * std::cos(t) + 0.001}};
    r.trajectory.push_back(s);
    if (startsNewPeriod(t, r.local_paths, rig::kLocalPathPeriod)) {
      rig::LocalPathSample band{t, {}};
      for (int k = 0; k < 40; ++k) band.points.push_back({x + 0.05 * k, y + 0.01 * k});
      r.local_paths.push_back(band);
    }
  }
  for (double t = 0; t <= seconds; t += 0.05) r.plan.trajectory.push_back({t, {-3 + 6 * t / seconds, -2 + 0.7 * std::sin(t), 0}, 0.3, 0});
  r.sim_time_s = seconds;
  return r;
}

// The JSON array after "key":[, up to its closing bracket (flat arrays only).
std::string flatArray(const std::string& json, const std::string& key) {
  const auto from = json.find("\"" + key + "\":[");
  if (from == std::string::npos) return "(none)";
  const auto open = json.find('[', from);
  return json.substr(open + 1, json.find(']', open) - open - 1);
}

// RFC 4648 base64 back to bytes (the test's own, to check the report's encoder).
std::string base64Decode(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned bits = 0;
  int count = 0;
  for (char ch : text) {
    if (ch == '=') break;
    bits = (bits << 6) | unsigned(alphabet.find(ch));
    if ((count += 6) >= 8) out += char((bits >> (count -= 8)) & 0xFF);
  }
  return out;
}

// The strings of the JSON array after "key":[ (strings without escapes only).
std::vector<std::string> stringArray(const std::string& json, const std::string& key) {
  std::vector<std::string> out;
  const auto from = json.find("\"" + key + "\":[");
  if (from == std::string::npos) return out;
  for (auto p = json.find('[', from) + 1; json[p] == '"' || json[p] == ',';) {
    if (json[p] == ',') { ++p; continue; }
    const auto end = json.find('"', p + 1);
    out.push_back(json.substr(p + 1, end - p - 1));
    p = end + 1;
  }
  return out;
}

}  // namespace

TEST(ReplayJson, SamplesTheFirstRowOfEachTenthOfASecondAndTheLast) {
  const world::Scenario s = roomWithAMover();
  rig::RunResult r = syntheticRun(1.0, 20);
  r.trajectory.push_back({1.0123, {0.5, 0.25, 0.0}, 0, 0, 0, 0, false, {}});  // a collision's last row: no estimate
  const std::string json = replayJson(s, r);
  EXPECT_EQ(flatArray(json, "t"), "0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1,1.012");
  // Poses to 1 mm / 1 mrad; the row without an estimate holds nulls.
  const std::string truth = flatArray(json, "truth"), estimate = flatArray(json, "estimate");
  EXPECT_EQ(truth.substr(0, truth.find(",", truth.find(",", truth.find(",") + 1) + 1)), "-3,-2,0.7");
  EXPECT_EQ(estimate.substr(0, estimate.find(",", estimate.find(",", estimate.find(",") + 1) + 1)), "-2.988,-2.011,0.701");
  EXPECT_EQ(estimate.substr(estimate.size() - 15), ",null,null,null");
  EXPECT_EQ(truth.substr(truth.size() - 10), "0.5,0.25,0");
}

TEST(ReplayJson, MoversAreAtTheirPlaceAtEachTimeAndBandsAtTheirBin) {
  const world::Scenario s = roomWithAMover();
  rig::RunResult r = syntheticRun(1.0, 20);
  r.local_paths.erase(r.local_paths.begin() + 3);  // no band at 0.3 s
  const std::string json = replayJson(s, r);
  // The static box once; the shuttle (0.5 m/s from (0, -1)) at every replay time.
  EXPECT_NE(json.find("{\"shape\":\"box\",\"mapped\":true,\"size\":[0.5,0.4],\"yaw\":0.524,\"at\":[1,1],\"path\":[]}"),
            std::string::npos);
  EXPECT_NE(json.find("\"at\":[0,-1,0.05,-1,0.1,-1,0.15,-1,0.2,-1,0.25,-1,0.3,-1,0.35,-1,0.4,-1,0.45,-1,0.5,-1],"),
            std::string::npos);
  // One band per replay time, [] where its bin has none.
  const auto band = json.find("\"band\":[[");
  ASSERT_NE(band, std::string::npos);
  EXPECT_EQ(json.substr(band, 31), "\"band\":[[-3,-2,-2.95,-1.99,-2.9");
  std::size_t bands = 0, empty = 0;
  for (auto p = json.find('[', band + 8); p != std::string::npos; p = json.find('[', p + 1)) {
    ++bands;
    empty += json[p + 1] == ']';
  }
  EXPECT_EQ(bands, 11u);
  EXPECT_EQ(empty, 1u);
}

TEST(ReplayJson, TruthRunsHaveNoEstimateNorBandAndTheBytesRepeat) {
  const world::Scenario s = roomWithAMover();
  rig::RunResult r = syntheticRun(2.0, 20);
  r.localization = "truth";
  r.local_paths.clear();
  const std::string json = replayJson(s, r);
  EXPECT_EQ(json.find("\"estimate\""), std::string::npos);
  EXPECT_EQ(json.find("\"band\""), std::string::npos);
  EXPECT_EQ(json, replayJson(s, r));
}

TEST(ReplayJson, ARecordedRunCarriesItsThumbnailsAsJpegsOfTheirSizeAndColour) {
  const world::Scenario s = roomWithAMover();
  rig::RunResult r = syntheticRun(1.0, 20);
  EXPECT_EQ(replayJson(s, r).find("\"frames\""), std::string::npos);  // no recording, no frames
  const std::vector<std::array<int, 3>> colours = {{200, 40, 40}, {40, 200, 40}, {40, 40, 200}};
  for (std::size_t k = 0; k < colours.size(); ++k) {
    rig::CameraThumbnail th{0.25 * k + 0.0167, 96, 72, {}};
    for (int i = 0; i < 96 * 72; ++i)
      for (int c : colours[k]) th.rgb.push_back(std::uint8_t(c));
    r.thumbnails.push_back(th);
  }
  const std::string json = replayJson(s, r);
  const auto frames = json.find("\"frames\":{");
  ASSERT_NE(frames, std::string::npos);
  EXPECT_EQ(flatArray(json.substr(frames), "t"), "0.017,0.267,0.517");
  const std::vector<std::string> images = stringArray(json.substr(frames), "image");
  ASSERT_EQ(images.size(), 3u);
  const std::string prefix = "data:image/jpeg;base64,";
  for (std::size_t k = 0; k < images.size(); ++k) {
    ASSERT_EQ(images[k].substr(0, prefix.size()), prefix);
    const std::string jpeg = base64Decode(images[k].substr(prefix.size()));
    const cv::Mat bgr = cv::imdecode(std::vector<unsigned char>(jpeg.begin(), jpeg.end()), cv::IMREAD_COLOR);
    ASSERT_EQ(bgr.cols, 96) << k;
    ASSERT_EQ(bgr.rows, 72) << k;
    const cv::Scalar mean = cv::mean(bgr);  // B G R
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[2 - c], colours[k][c], 4.0) << "frame " << k << " channel " << c;
  }
  EXPECT_EQ(json, replayJson(s, r));
}

TEST(ReplaySectionHtml, KeepsTheDataInsideItsScriptElement) {
  const std::string html = replaySectionHtml("{\"x\":\"</script><b>\"}");
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  EXPECT_NE(html.find("<\\/script><b>"), std::string::npos);
  EXPECT_NE(html.find("<input id=\"replay-slider\" type=\"range\""), std::string::npos);
  EXPECT_NE(html.find("<canvas id=\"replay-canvas\""), std::string::npos);
  EXPECT_NE(html.find("<img id=\"replay-frame\""), std::string::npos);
}

TEST(RunReportHtml, ASixtySecondVslamTebReportStaysBelowFiveMegabytes) {
  // Recording rate of a run: [run] control_rate_hz's default, 20 Hz; a band kept every 0.1 s.
  const world::Scenario s = roomWithAMover();
  const rig::RunResult r = syntheticRun(60.0, 20);
  const std::vector<HtmlFigure> figures = {
      {"trajectory.png", "top view", trajectoryPng(s, r.problem, r.plan, {}, &r, "replay_room")},
      {"timeseries.png", "time series", timeSeriesPng(r.trajectory, "replay_room")}};
  const std::string html = runReportHtml(s, r, metricsObject(r, 1), figures);
  const std::string json = replayJson(s, r);
  EXPECT_LT(html.size(), 5u << 20);
  // The replay is what grows with the run: 601 samples of poses and bands in well under 1 MB.
  EXPECT_LT(json.size(), 1u << 20);
  EXPECT_GT(json.size(), 601u * 40 * 2 * 4);  // the bands are in it, every one
  std::printf("60 s report: %zu bytes, replay data %zu bytes\n", html.size(), json.size());
}
