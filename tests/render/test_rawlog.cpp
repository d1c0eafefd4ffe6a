// Rawlog writing and streaming reading: round trip, atomic output, both rawlog formats, MRPT's
// sample dataset, MRPT's own rawlog-edit reading our files, and damaged files giving one clear
// lightnav::Error.
#include <gtest/gtest.h>

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/io/CFileOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "lightnav/common/error.h"
#include "lightnav/common/random.h"
#include "lightnav/render/mrpt_observation.h"
#include "lightnav/render/rawlog_reader.h"
#include "lightnav/render/rawlog_writer.h"
#include "lightnav/render/renderer.h"
#include "render_test_support.h"

namespace lightnav::render {
namespace {

const char* const kMrptSample = "/usr/share/mrpt/datasets/tests_rgbd.rawlog";

class Rawlog : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/lightnav-rawlog-test-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::vector<std::string> filesInDir() const {
    std::vector<std::string> names;
    FILE* p = ::popen(("ls -A '" + dir_ + "'").c_str(), "r");
    char line[512];
    while (p && std::fgets(line, sizeof line, p)) names.push_back(std::string(line, std::strcspn(line, "\n")));
    if (p) ::pclose(p);
    return names;
  }
  static std::string readBytes(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  static void writeBytes(const std::string& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary);
    out << bytes;
  }
  // The message of the lightnav::Error that reading the whole file throws ("" if none).
  static std::string readAllError(const std::string& p, std::size_t* observationsBefore = nullptr) {
    std::size_t n = 0;
    try {
      RawlogReader reader(p);
      while (reader.next()) ++n;
    } catch (const Error& e) {
      if (observationsBefore) *observationsBefore = n;
      return e.what();
    }
    if (observationsBefore) *observationsBefore = n;
    return "";
  }
  // Three small rendered frames with odometry and ground truth after each.
  void writeRun(const std::string& p, std::vector<RgbdFrame>* frames = nullptr) {
    world::Scenario s = test::scenarioFromText("[obstacle.box]\nshape = box\ncenter = 1 0\nsize = 0.5 0.5 0.5\n");
    s.camera.width = 64, s.camera.height = 48;
    Renderer renderer(s, RenderOptions{});
    RawlogWriter writer(p);
    for (int i = 0; i < 3; ++i) {
      const Pose2 pose{-1.0 + 0.1 * i, 0.05 * i, 0.02 * i};
      const RgbdFrame f = renderer.render(pose, i / 30.0, std::uint64_t(i));
      writer.writeFrame(f);
      writer.writeOdometry(i / 30.0, {pose.x + 0.01, pose.y, pose.theta}, 0.3, 0.1);
      writer.writeGroundTruth(i / 30.0, pose);
      if (frames) frames->push_back(f);
    }
    EXPECT_EQ(writer.observationCount(), 9u);
    writer.close();
  }
  std::string dir_;
};

TEST_F(Rawlog, WriteThenStreamBackEveryObservation) {
  std::vector<RgbdFrame> frames;
  writeRun(path("run.rawlog"), &frames);
  EXPECT_EQ(filesInDir(), std::vector<std::string>{"run.rawlog"});  // the temporary file is gone

  RawlogReader reader(path("run.rawlog"));
  for (int i = 0; i < 3; ++i) {
    auto scan = std::dynamic_pointer_cast<mrpt::obs::CObservation3DRangeScan>(reader.next());
    ASSERT_TRUE(scan);
    EXPECT_EQ(scan->sensorLabel, kDefaultRgbdSensorLabel);
    const RgbdFrame back = frameFromObservation(*scan, "run.rawlog", kSimulationEpoch);
    EXPECT_EQ(back.rgb, frames[i].rgb);
    EXPECT_EQ(back.depth_mm, frames[i].depth_mm);
    EXPECT_NEAR(back.timestamp, i / 30.0, 1e-6);

    auto odo = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(reader.next());
    ASSERT_TRUE(odo);
    EXPECT_EQ(odo->sensorLabel, kDefaultOdometrySensorLabel);
    EXPECT_NEAR(odo->odometry.x(), -1.0 + 0.1 * i + 0.01, 1e-12);
    EXPECT_NEAR(odo->odometry.phi(), 0.02 * i, 1e-12);
    EXPECT_TRUE(odo->hasVelocities);
    EXPECT_NEAR(odo->velocityLocal.vx, 0.3, 1e-12);
    EXPECT_NEAR(odo->velocityLocal.omega, 0.1, 1e-12);

    auto truth = std::dynamic_pointer_cast<mrpt::obs::CObservationRobotPose>(reader.next());
    ASSERT_TRUE(truth);
    EXPECT_NEAR(truth->pose.mean.y(), 0.05 * i, 1e-12);
    EXPECT_NEAR(truth->pose.mean.yaw(), 0.02 * i, 1e-12);
  }
  EXPECT_EQ(reader.next(), nullptr);
  EXPECT_EQ(reader.next(), nullptr);  // and stays at the end
  EXPECT_EQ(reader.objectsRead(), 9u);

  RawlogReader scans(path("run.rawlog"));
  int n = 0;
  while (scans.nextRangeScan()) ++n;
  EXPECT_EQ(n, 3);
}

TEST_F(Rawlog, AnUnfinishedWriterLeavesNoFileBehind) {
  {
    RawlogWriter writer(path("run.rawlog"));
    writer.writeOdometry(0, {0, 0, 0}, 0, 0);
  }  // destroyed without close(): an interrupted run
  EXPECT_TRUE(filesInDir().empty());
  EXPECT_THROW(RawlogWriter(path("no/such/dir/run.rawlog")), Error);
}

TEST_F(Rawlog, ReadsTheActionsAndSensoryFramesFormat) {
  {
    mrpt::io::CFileGZOutputStream out(path("sf.rawlog"));
    auto archive = mrpt::serialization::archiveFrom(out);
    mrpt::obs::CActionCollection actions;
    mrpt::obs::CActionRobotMovement2D move;
    move.computeFromOdometry(mrpt::poses::CPose2D(0.1, 0, 0), mrpt::obs::CActionRobotMovement2D::TMotionModelOptions());
    actions.insert(move);
    mrpt::obs::CSensoryFrame frame;
    auto odo = std::make_shared<mrpt::obs::CObservationOdometry>();
    odo->sensorLabel = "A";
    auto odo2 = std::make_shared<mrpt::obs::CObservationOdometry>();
    odo2->sensorLabel = "B";
    frame.insert(odo);
    frame.insert(odo2);
    archive << actions << frame << actions << frame;
  }
  RawlogReader reader(path("sf.rawlog"));
  std::vector<std::string> labels;
  while (auto obs = reader.next()) labels.push_back(obs->sensorLabel);
  EXPECT_EQ(labels, (std::vector<std::string>{"A", "B", "A", "B"}));
  EXPECT_EQ(reader.objectsRead(), 4u);
  EXPECT_EQ(reader.skippedObjects(), 2u);
}

TEST_F(Rawlog, ReadsMrptsSampleRgbdDataset) {
  struct stat st {};
  ASSERT_EQ(::stat(kMrptSample, &st), 0) << kMrptSample << " is missing: install the Debian package mrpt-common";
  RawlogReader reader(kMrptSample);
  auto scan = reader.nextRangeScan();
  ASSERT_TRUE(scan);
  EXPECT_EQ(scan->sensorLabel, "OPENNI2");
  const RgbdFrame f = frameFromObservation(*scan, kMrptSample);
  EXPECT_GT(f.width(), 0);
  EXPECT_GT(f.height(), 0);
  EXPECT_GT(f.intrinsics.fx, 100);
  std::size_t valid = 0;
  for (auto d : f.depth_mm) valid += d > 0;
  EXPECT_GT(valid, f.depth_mm.size() / 2);
  EXPECT_EQ(reader.next(), nullptr);
}

TEST_F(Rawlog, MrptsRawlogEditReadsOurFiles) {
  if (std::system("command -v rawlog-edit >/dev/null 2>&1") != 0) GTEST_SKIP() << "rawlog-edit (mrpt-apps) not installed";
  writeRun(path("run.rawlog"));
  FILE* p = ::popen(("rawlog-edit --info -i '" + path("run.rawlog") + "' 2>&1").c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string info;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) info += buf;
  EXPECT_EQ(::pclose(p), 0) << info;
  EXPECT_NE(info.find("Overall number of objects         : 9"), std::string::npos) << info;
  EXPECT_NE(info.find("All sensor labels                 : GROUND_TRUTH, ODOMETRY, RGBD"), std::string::npos) << info;
  // Timestamps are valid (not MRPT's "invalid" zero) from the first frame at t = 0 on.
  EXPECT_NE(info.find("Earliest timestamp                : 1000000000.000000"), std::string::npos) << info;
}

TEST_F(Rawlog, TruncatedFilesGiveOneClearError) {
  writeRun(path("run.rawlog"));
  const std::string bytes = readBytes(path("run.rawlog"));
  for (double fraction : {0.1, 0.5, 0.9}) {
    const std::string cut = path("cut.rawlog");
    writeBytes(cut, bytes.substr(0, std::size_t(bytes.size() * fraction)));
    std::size_t before = 0;
    const std::string message = readAllError(cut, &before);
    EXPECT_EQ(message.rfind(cut + ": corrupt or truncated rawlog at object ", 0), 0u) << message;
    EXPECT_NE(message.find("(expected a complete MRPT-serialized object)"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line only: " << message;
    EXPECT_LT(before, 9u);
  }
  // Only the gzip trailer missing: the data is all there but the stream ends early.
  writeBytes(path("cut.rawlog"), bytes.substr(0, bytes.size() - 4));
  EXPECT_NE(readAllError(path("cut.rawlog")).find("corrupt or truncated rawlog"), std::string::npos);
}

TEST_F(Rawlog, TruncatedUncompressedFilesGiveOneClearError) {
  {
    mrpt::io::CFileOutputStream out(path("plain.rawlog"));
    auto archive = mrpt::serialization::archiveFrom(out);
    for (int i = 0; i < 3; ++i) {
      mrpt::obs::CObservationOdometry odo;
      odo.sensorLabel = "ODO";
      archive << odo;
    }
  }
  RawlogReader whole(path("plain.rawlog"));
  int n = 0;
  while (whole.next()) ++n;
  EXPECT_EQ(n, 3);
  const std::string bytes = readBytes(path("plain.rawlog"));
  writeBytes(path("cut.rawlog"), bytes.substr(0, bytes.size() / 2));
  const std::string message = readAllError(path("cut.rawlog"));
  EXPECT_NE(message.find("corrupt or truncated rawlog at object 2"), std::string::npos) << message;
  EXPECT_NE(message.find("the file ends inside the object"), std::string::npos) << message;
}

TEST_F(Rawlog, GarbageAndOtherFilesGiveOneClearError) {
  Random rng(3);
  std::string garbage(5000, '\0');
  for (auto& ch : garbage) ch = char(rng.nextU64() & 255);
  writeBytes(path("garbage.rawlog"), garbage);
  std::string message = readAllError(path("garbage.rawlog"));
  EXPECT_EQ(message.rfind(path("garbage.rawlog") + ": corrupt or truncated rawlog at object 1 (byte 0", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;

  writeBytes(path("text.rawlog"), "[scenario]\nname = not a rawlog\n");
  EXPECT_NE(readAllError(path("text.rawlog")).find("corrupt or truncated rawlog at object 1"), std::string::npos);

  // A valid gzip file whose content is not an MRPT archive.
  {
    mrpt::io::CFileGZOutputStream out(path("gz.rawlog"));
    const std::string text = "hello, this is not a rawlog";
    out.Write(text.data(), text.size());
  }
  EXPECT_NE(readAllError(path("gz.rawlog")).find("corrupt or truncated rawlog at object 1"), std::string::npos);

  writeBytes(path("empty.rawlog"), "");
  EXPECT_EQ(readAllError(path("empty.rawlog")), path("empty.rawlog") + ": empty file (expected an MRPT rawlog)");
  EXPECT_EQ(readAllError(path("missing.rawlog")), path("missing.rawlog") + ": cannot open rawlog: no such file");
  EXPECT_EQ(readAllError(dir_), dir_ + ": cannot open rawlog: not a regular file");
}

}  // namespace
}  // namespace lightnav::render
