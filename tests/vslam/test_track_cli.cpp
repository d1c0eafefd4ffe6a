// `lightnav track` end to end: the real TUM sequence (skipped without ../shared/data), the same
// outputs on one thread and several, and bad input (one line, exit 2, nothing written).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

#include "cli_runner.h"
#include "tum_data.h"
#ifdef LIGHTNAV_TEST_RAWLOG
#include <cmath>

#include "lightnav/render/rawlog_writer.h"
#include "lightnav/render/renderer.h"
#include "lightnav/world/scenario_loader.h"
#endif

using namespace lightnav::testutil;

namespace {

const std::string kTum = lightnav::test::tumFolder("tum_fr1_rpy_head120");

int lineCount(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// One line on stderr, "lightnav: error: ...", exit 2, and `out` not created.
void expectBadInput(const std::string& args, const std::string& out, const std::string& fragment) {
  const CliResult r = runLightnav(args + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("lightnav: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << "expected '" << fragment << "' in: " << r.err;
  EXPECT_FALSE(pathExists(out)) << out << " was created for: " << args;
}

// A TUM folder of the first n frames of the shared sequence (symlinked images), without ground truth.
std::string smallCopy(const std::string& name, int n) {
  const std::string d = scratchDir(name);
  std::system(("ln -s '" + kTum + "/rgb' '" + d + "/rgb' && ln -s '" + kTum + "/depth' '" + d + "/depth'").c_str());
  std::ifstream in(kTum + "/rgbd_assoc.txt");
  std::ofstream out(d + "/rgbd_assoc.txt");
  std::string line;
  for (int i = 0; i < n && std::getline(in, line); ++i) out << line << "\n";
  return d;
}

// frames.csv without its wall-time column (ms).
std::string withoutMsColumn(const std::string& csv) {
  std::istringstream in(csv);
  std::string line, out;
  int msColumn = -1;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
    if (msColumn < 0) msColumn = int(std::find(cells.begin(), cells.end(), "ms") - cells.begin());
    if (msColumn < int(cells.size())) cells.erase(cells.begin() + msColumn);
    for (const std::string& c : cells) out += c + ",";
    out += "\n";
  }
  return out;
}

// metrics.json without its wall-time fields.
std::map<std::string, std::string> withoutTimings(std::map<std::string, std::string> m) {
  for (auto it = m.begin(); it != m.end();)
    it = it->first.find("ms_") != std::string::npos || it->first.find("_ms") != std::string::npos ||
                 it->first == "frames_per_s"
             ? m.erase(it)
             : std::next(it);
  return m;
}

}  // namespace

TEST(TrackCli, Fr1RpyWritesTrajectoryMetricsAndFigure) {
  LIGHTNAV_SKIP_WITHOUT_TUM(kTum);
  const std::string out = scratchDir("track_fr1") + "/run";
  const CliResult r = runLightnav("track --tum " + kTum + " --camera fr1 --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("120 frames, 0 lost"), std::string::npos) << r.err;
  const std::string traj = readFile(out + "/trajectory.txt");
  EXPECT_EQ(lineCount(traj), 121);  // a comment line and 120 poses
  std::istringstream first(traj.substr(traj.find('\n') + 1));
  double v[8];
  for (double& x : v) ASSERT_TRUE(bool(first >> x));
  EXPECT_NEAR(v[0], 1305031229.528748, 1e-6);  // the first colour image's stamp
  EXPECT_NEAR(v[7], 1.0, 1e-6);                // identity at the start
  auto m = readFlatJson(out + "/metrics.json");
  EXPECT_EQ(m["frames"], "120");
  EXPECT_EQ(m["lost_frames"], "0");
  EXPECT_EQ(m["epipolar_culling"], "true");
  ASSERT_TRUE(m.count("ate_rmse_m"));
  EXPECT_LE(std::stod(m["ate_rmse_m"]), 0.025);
  EXPECT_GT(std::stod(m["ate_rmse_m"]), 0.0);
  for (const char* k : {"ms_per_frame_mean", "ms_per_frame_median", "rpe_m_per_s", "rpe_deg_per_s"}) {
    ASSERT_TRUE(m.count(k)) << k;
    EXPECT_GT(std::stod(m[k]), 0.0) << k;
  }
  EXPECT_EQ(readFile(out + "/trajectory.png").substr(1, 3), "PNG");
  EXPECT_EQ(lineCount(readFile(out + "/frames.csv")), 121);
}

TEST(TrackCli, WithoutCullingAndWithoutGroundTruth) {
  LIGHTNAV_SKIP_WITHOUT_TUM(kTum);
  const std::string d = smallCopy("track_small", 15);
  const std::string out = scratchDir("track_small_out") + "/run";
  const CliResult r = runLightnav("track --tum " + d + " --camera fr1 --no-epipolar-culling --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto m = readFlatJson(out + "/metrics.json");
  EXPECT_EQ(m["frames"], "15");
  EXPECT_EQ(m["epipolar_culling"], "false");
  EXPECT_EQ(m.count("ate_rmse_m"), 0u);  // no groundtruth.txt in the copy
  EXPECT_EQ(lineCount(readFile(out + "/trajectory.txt")), 16);
}

// The frame pipeline changes the timing only: trajectory, per-frame rows and metrics as on one thread.
TEST(TrackCli, TwoThreadsWriteWhatOneWrites) {
  LIGHTNAV_SKIP_WITHOUT_TUM(kTum);
  const std::string base = scratchDir("track_threads");
  for (const char* n : {"1", "2"}) {
    const CliResult r = runLightnav("track --tum " + kTum + " --camera fr1 --threads " + n + " --out " + base + "/t" + n);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const std::string t1 = readFile(base + "/t1/trajectory.txt");
  EXPECT_EQ(lineCount(t1), 121);
  EXPECT_EQ(t1, readFile(base + "/t2/trajectory.txt"));
  const std::string f1 = withoutMsColumn(readFile(base + "/t1/frames.csv"));
  EXPECT_EQ(f1.find(",ms,"), std::string::npos);
  EXPECT_EQ(f1, withoutMsColumn(readFile(base + "/t2/frames.csv")));
  const auto m1 = withoutTimings(readFlatJson(base + "/t1/metrics.json"));
  EXPECT_EQ(m1.count("ate_rmse_m"), 1u);
  EXPECT_EQ(m1, withoutTimings(readFlatJson(base + "/t2/metrics.json")));
}

TEST(TrackCli, BadInputIsOneLineExit2AndNothingWritten) {
  const std::string base = scratchDir("track_bad");
  expectBadInput("track", base + "/a", "expected --tum DIR");
  expectBadInput("track --tum " + base + "/none --camera fr1", base + "/b", "not a directory");
  expectBadInput("track --tum " + base + " --camera fr1", base + "/c", "no rgbd_assoc.txt and no rgb.txt");
  expectBadInput("track --tum " + base + " --frobnicate", base + "/d", "unknown option '--frobnicate'");
  expectBadInput("track --tum " + base + " --camera fr9", base + "/e", "--camera fr9");
  expectBadInput("track --tum " + base, base + "/f", "cannot tell the camera");
  expectBadInput("track --tum " + base + " --camera fr1 --set vslam.featurs=500", base + "/g", "did you mean 'features'");
  expectBadInput("track --tum " + base + " --camera fr1 --set vslam.features=abc", base + "/h", "[vslam] features");
  expectBadInput("track --tum " + base + " --camera fr1 --set planner.cbf.dt=1", base + "/i", "expected vslam.KEY=VALUE");
  expectBadInput("track --tum " + base + " --camera fr1 --threads 0", base + "/l", "--threads 0: expected an integer from 1");
  expectBadInput("track --tum " + base + " --camera fr1 --threads two", base + "/m", "--threads two: expected an integer");
  // Malformed folders.
  std::ofstream(base + "/rgb.txt") << "# colour\n1.0 rgb/1.png\nnot a line\n";
  std::ofstream(base + "/depth.txt") << "1.0 depth/1.png\n";
  expectBadInput("track --tum " + base + " --camera fr1", base + "/j", "rgb.txt:3: expected 'timestamp filename'");
  std::ofstream(base + "/rgb.txt") << "1.0 rgb/1.png\n";
  expectBadInput("track --tum " + base + " --camera fr1", base + "/k", "rgb/1.png (rgb.txt line 1): no such image file");
}

TEST(TrackCli, AnUnreadableImageMidwayWritesNothing) {
  LIGHTNAV_SKIP_WITHOUT_TUM(kTum);
  // Five good frames, then a truncated PNG.
  const std::string d = scratchDir("track_broken");
  std::system(("mkdir -p '" + d + "/rgb' && cp '" + kTum + "/rgbd_assoc.txt' '" + d + "/' && ln -s '" + kTum + "/depth' '" + d + "/depth'").c_str());
  std::ifstream in(kTum + "/rgbd_assoc.txt");
  std::string line;
  for (int i = 0; i < 6 && std::getline(in, line); ++i) {
    const std::string rgb = line.substr(line.find(' ') + 1, line.find(' ', line.find(' ') + 1) - line.find(' ') - 1);
    if (i < 5) std::system(("ln -s '" + kTum + "/" + rgb + "' '" + d + "/" + rgb + "'").c_str());
    else std::ofstream(d + "/" + rgb) << "\x89PNG\r\n\x1a\n truncated";
  }
  std::system(("head -6 '" + kTum + "/rgbd_assoc.txt' > '" + d + "/rgbd_assoc.txt'").c_str());
  // The same on the frame pipeline, where frame 5 is decoded on another thread.
  for (const char* threads : {"1", "2", "3"})
    expectBadInput("track --tum " + d + " --camera fr1 --threads " + threads, d + "/out", "cannot decode the image: truncated PNG");
}

#ifdef LIGHTNAV_TEST_RAWLOG
// A short rendered drive of the paper room recorded as a rawlog (frames and the car's true pose)
// and tracked from the log: no lost frames, sub-centimetre ATE (a global-shutter camera).
TEST(TrackCli, RawlogOfARenderedDrive) {
  using namespace lightnav;
  const world::Scenario s = world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini");
  render::Renderer renderer(s, render::RenderOptions{});
  const std::string d = scratchDir("track_rawlog");
  {
    render::RawlogWriter w(d + "/drive.rawlog");
    for (int i = 0; i < 45; ++i) {
      const double t = i / 30.0;
      const Pose2 car{-4.0 + 0.3 * t * 0.7071, -4.0 + 0.3 * t * 0.7071, 0.785 + 0.3 * std::sin(2.0 * t)};
      const render::RgbdFrame f = renderer.render(car, t, std::uint64_t(i));
      w.writeFrame(f);
      w.writeGroundTruth(t, car);
    }
    w.close();
  }
  const std::string out = d + "/run";
  const CliResult r = runLightnav("track --rawlog " + d + "/drive.rawlog --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto m = readFlatJson(out + "/metrics.json");
  EXPECT_EQ(m["frames"], "45");
  EXPECT_EQ(m["lost_frames"], "0");
  EXPECT_EQ(m["input"], "rawlog");
  ASSERT_TRUE(m.count("ate_rmse_m"));
  EXPECT_LT(std::stod(m["ate_rmse_m"]), 0.01);
  std::remove((d + "/drive.rawlog").c_str());
  // A damaged log: one line, exit 2, nothing written.
  std::ofstream(d + "/bad.rawlog") << "this is not a rawlog";
  expectBadInput("track --rawlog " + d + "/bad.rawlog", d + "/bad", "bad.rawlog");
  expectBadInput("track --rawlog " + d + "/none.rawlog", d + "/none", "none.rawlog");
  expectBadInput("track --rawlog " + d + "/x.rawlog --camera fr1", d + "/cam", "--camera is for --tum");
  expectBadInput("track --rawlog a --tum b", d + "/both", "expected --tum DIR or --rawlog FILE");
}
#endif
