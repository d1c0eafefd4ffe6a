// lightnav run --record: run.rawlog holds one RGB-D frame, one odometry and one ground-truth
// observation per camera period, readable by lightnav's own streaming reader and by MRPT's
// rawlog-edit; groundtruth.txt has one TUM line per frame.
#include <gtest/gtest.h>
#include <mrpt/obs/CObservation3DRangeScan.h>

#include <cstdlib>
#include <sstream>

#include "cli_runner.h"
#include "lightnav/render/rawlog_reader.h"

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
  int scans = 0, others = 0;
  while (auto obs = reader.next()) {
    if (auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation3DRangeScan>(obs)) {
      EXPECT_EQ(scan->rangeImage.cols(), 160);
      EXPECT_TRUE(scan->hasIntensityImage);
      ++scans;
    } else {
      ++others;
    }
  }
  EXPECT_EQ(scans, gtLines);
  EXPECT_EQ(others, 2 * gtLines);  // odometry and ground truth
  if (std::system("command -v rawlog-edit >/dev/null 2>&1") == 0) {
    const std::string out = dir + "/info.txt";
    ASSERT_EQ(std::system(("rawlog-edit --info -i " + dir + "/run.rawlog >" + out + " 2>&1").c_str()), 0);
    const std::string info = readFile(out);
    EXPECT_NE(info.find("RGBD"), std::string::npos) << info;
    EXPECT_NE(info.find("ODOMETRY"), std::string::npos) << info;
  }
}
