// lightnav run --record: run.rawlog holds one RGB-D frame, one odometry and one ground-truth
// observation per camera period, readable by lightnav's own streaming reader and by MRPT's
// rawlog-edit; groundtruth.txt has one TUM line per frame.
#include <gtest/gtest.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationComment.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cli_runner.h"
#include "lightnav/render/rawlog_reader.h"
#include "lightnav/render/recording_start.h"

using namespace lightnav::testutil;

TEST(Record, RawlogAndGroundTruthOfAPaperRoomRun) {
  const std::string dir = scratchDir("record") + "/r";
  const std::string room = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";
  // A small, slow camera keeps the test quick; the format does not depend on it.
  const CliResult r = runLightnav("run " + room + " --target t1 --record --set camera.width=160 --set camera.height=120 "
                                  "--set camera.rate_hz=5 --out " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream gt(readFile(dir + "/groundtruth.txt"));
  std::string line;
  int gtLines = 0;
  while (std::getline(gt, line))
    if (!line.empty() && line[0] != '#') {
      std::istringstream f(line);
      double v[8];
      for (double& x : v) ASSERT_TRUE(bool(f >> x)) << line;
      EXPECT_NEAR(v[3], 0.25, 1e-9);  // the camera's mount height
      EXPECT_NEAR(v[4] * v[4] + v[5] * v[5] + v[6] * v[6] + v[7] * v[7], 1.0, 1e-6);
      ++gtLines;
    }
  EXPECT_GT(gtLines, 5 * 10);  // t1 takes about 14 s at 5 Hz
  lightnav::render::RawlogReader reader(dir + "/run.rawlog");
  int scans = 0, starts = 0, others = 0;
  while (auto obs = reader.next()) {
    if (auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation3DRangeScan>(obs)) {
      EXPECT_EQ(scan->rangeImage.cols(), 160);
      EXPECT_TRUE(scan->hasIntensityImage);
      ++scans;
    } else if (auto comment = std::dynamic_pointer_cast<mrpt::obs::CObservationComment>(obs)) {
      // The known start (render/recording_start.h), once, before the first frame.
      EXPECT_EQ(scans, 0);
      const auto start = lightnav::render::parseRecordingStart(comment->text, "test");
      ASSERT_TRUE(start.has_value()) << comment->text;
      EXPECT_NEAR(start->car_start.x, -4.0, 1e-12);
      ++starts;
    } else {
      ++others;
    }
  }
  EXPECT_EQ(scans, gtLines);
  EXPECT_EQ(starts, 1);
  EXPECT_EQ(others, 2 * gtLines);  // odometry and ground truth
  if (std::system("command -v rawlog-edit >/dev/null 2>&1") == 0) {
    const std::string out = dir + "/info.txt";
    ASSERT_EQ(std::system(("rawlog-edit --info -i " + dir + "/run.rawlog >" + out + " 2>&1").c_str()), 0);
    const std::string info = readFile(out);
    EXPECT_NE(info.find("RGBD"), std::string::npos) << info;
    EXPECT_NE(info.find("ODOMETRY"), std::string::npos) << info;
  }
}

TEST(Record, ExportTumAndDamagedLogs) {
  const std::string dir = scratchDir("export");
  const std::string room = std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini";
  ASSERT_EQ(runLightnav("run " + room + " --target t3 --record --set camera.width=160 --set camera.height=120 "
                        "--set camera.rate_hz=4 --out " + dir + "/run").exit_code, 0);
  const CliResult e = runLightnav("export-tum " + dir + "/run/run.rawlog --out " + dir + "/tum");
  ASSERT_EQ(e.exit_code, 0) << e.err;
  // The camera pose composed from the log's car pose and sensor pose equals the recorder's own.
  auto body = [](const std::string& text) {
    std::string out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
      if (!l.empty() && l[0] != '#') out += l + "\n";
    return out;
  };
  const std::string gt = body(readFile(dir + "/tum/groundtruth.txt"));
  EXPECT_FALSE(gt.empty());
  EXPECT_EQ(gt, body(readFile(dir + "/run/groundtruth.txt")));
  // One rgb and one depth file per frame; depth is a 16-bit PNG (IHDR bit depth, byte 24).
  std::istringstream depthIndex(body(readFile(dir + "/tum/depth.txt")));
  std::string ts, file;
  int frames = 0;
  while (depthIndex >> ts >> file) {
    const std::string png = readFile(dir + "/tum/" + file);
    ASSERT_GT(png.size(), 25u) << file;
    EXPECT_EQ(int(static_cast<unsigned char>(png[24])), 16) << file;
    ++frames;
  }
  EXPECT_EQ(std::count(gt.begin(), gt.end(), '\n'), frames);
  // A log cut in half: one line, exit 2, no index written.
  const std::string log = readFile(dir + "/run/run.rawlog");
  {
    std::ofstream cut(dir + "/cut.rawlog", std::ios::binary);
    cut.write(log.data(), std::streamsize(log.size() / 2));
  }
  const CliResult bad = runLightnav("export-tum " + dir + "/cut.rawlog --out " + dir + "/tum_cut");
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  EXPECT_NE(bad.err.find("cut.rawlog"), std::string::npos) << bad.err;
  EXPECT_FALSE(pathExists(dir + "/tum_cut"));
  std::ofstream(dir + "/garbage.rawlog") << "this is not a rawlog at all";
  EXPECT_EQ(runLightnav("export-tum " + dir + "/garbage.rawlog --out " + dir + "/tum_g").exit_code, 2);
}
