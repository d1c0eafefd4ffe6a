// `lightnav import-tum` and `lightnav track --rawlog` on logs in MRPT's real-grabber form (images
// stored outside the log): the imported fr1_rpy sequence tracks exactly as the folder does, and
// `export-tum` of it gives the folder's ground truth back as groundtruth.txt; a
// missing or truncated external file is one line naming it, exit 2, nothing written; the actions +
// sensory frames layout of the same log reads the same. Tests that need ../shared/data skip
// without it.
#include <gtest/gtest.h>

#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>


#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cli_runner.h"
#include "tum_data.h"
#include "lightnav/render/rawlog_reader.h"

using namespace lightnav::testutil;

namespace {

const std::string kTum = lightnav::test::tumFolder("tum_fr1_rpy_head120");

int lineCount(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

// trajectory.txt without its comment line (which names the input).
std::string poses(const std::string& out) {
  const std::string t = readFile(out + "/trajectory.txt");
  return t.substr(t.find('\n') + 1);
}

std::string firstImage(const std::string& imagesDir, const std::string& suffix) {
  FILE* p = ::popen(("ls '" + imagesDir + "' | grep '" + suffix + "$' | head -1").c_str(), "r");
  char buf[512] = {0};
  if (p && std::fgets(buf, sizeof buf, p)) buf[std::strcspn(buf, "\n")] = 0;
  if (p) ::pclose(p);
  return imagesDir + "/" + buf;
}

// An imported log of the first n frames in a fresh folder; returns the log's path.
std::string importSmall(const std::string& name, int n) {
  const std::string log = scratchDir(name) + "/s.rawlog";
  const CliResult r = runLightnav("import-tum " + kTum + " --max-frames " + std::to_string(n) + " --out " + log);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return log;
}

// `args` fails as bad input: exit 2, one line naming `fragment`, `out` not created.
void expectOneLine(const std::string& args, const std::string& out, const std::vector<std::string>& fragments) {
  const CliResult r = runLightnav(args + " --out " + out);
  EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_EQ(r.err.rfind("lightnav: error: ", 0), 0u) << r.err;
  for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << "expected '" << f << "' in: " << r.err;
  EXPECT_FALSE(pathExists(out)) << out << " was created for: " << args;
}

// The "timestamp tx ty tz qx qy qz qw" rows of a TUM trajectory file, comments skipped.
std::vector<std::vector<double>> tumRows(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (l.empty() || l[0] == '#') continue;
    std::istringstream f(l);
    std::vector<double> row(8);
    for (double& v : row) f >> v;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST(ImportTum, ExportingTheImportedLogGivesTheFoldersGroundTruthBack) {
  LIGHTNAV_SKIP_WITHOUT_TUM(kTum);
  const std::string log = importSmall("import_export_gt", 10);
  const std::string out = log.substr(0, log.rfind('/')) + "/tum";
  const CliResult e = runLightnav("export-tum " + log + " --out " + out);
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.err.find("10 frames, 497 ground-truth poses"), std::string::npos) << e.err;
  const auto exported = tumRows(readFile(out + "/groundtruth.txt")), original = tumRows(readFile(kTum + "/groundtruth.txt"));
  ASSERT_EQ(exported.size(), original.size());
  for (std::size_t i = 0; i < original.size(); ++i) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(exported[i][k], original[i][k], 2e-6) << "row " << i << " field " << k;
    // The same rotation: q or -q, the file's 4-decimal quaternions normalised on the way.
    const double sign = exported[i][7] * original[i][7] < 0 ? -1 : 1;
    for (int k = 4; k < 8; ++k) EXPECT_NEAR(sign * exported[i][k], original[i][k], 2e-4) << "row " << i << " field " << k;
  }
}

TEST(ImportTum, TrackingTheImportedLogGivesTheFoldersTrajectoryExactly) {
  LIGHTNAV_SKIP_WITHOUT_TUM(kTum);
  const std::string d = scratchDir("import_fr1");
  const CliResult imp = runLightnav("import-tum " + kTum + " --out " + d + "/fr1.rawlog");
  ASSERT_EQ(imp.exit_code, 0) << imp.err;
  EXPECT_NE(imp.err.find("120 frames, 497 ground-truth poses"), std::string::npos) << imp.err;
  // The images beside the log, MRPT's layout: a colour PNG and a range file per frame.
  FILE* p = ::popen(("ls '" + d + "/fr1_Images' | wc -l").c_str(), "r");
  int files = 0;
  ASSERT_EQ(std::fscanf(p, "%d", &files), 1);
  ::pclose(p);
  EXPECT_EQ(files, 240);
  const std::string rgb0 = firstImage(d + "/fr1_Images", "_INT.png");
  EXPECT_EQ(readFile(rgb0), readFile(kTum + "/rgb/1305031229.528748.png"));  // the TUM file byte for byte

  const CliResult a = runLightnav("track --tum " + kTum + " --out " + d + "/tum");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const CliResult b = runLightnav("track --rawlog " + d + "/fr1.rawlog --out " + d + "/rawlog");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(lineCount(poses(d + "/rawlog")), 120);
  EXPECT_EQ(poses(d + "/rawlog"), poses(d + "/tum"));  // bit for bit (printed as track prints them)
  auto ma = readFlatJson(d + "/tum/metrics.json"), mb = readFlatJson(d + "/rawlog/metrics.json");
  EXPECT_EQ(mb["camera"], "fr1");  // the log names its TUM camera
  for (const char* key : {"frames", "tracked_frames", "lost_frames", "keyframes", "map_points", "ate_rmse_m", "ate_pairs",
                          "rpe_m_per_s", "rpe_deg_per_s"})
    EXPECT_EQ(mb[key], ma[key]) << key;

  // MRPT's own tool reads the log (mrpt-apps is in scripts/setup.sh).
  if (std::system("command -v rawlog-edit >/dev/null 2>&1") == 0) {
    const std::string info = d + "/info.txt";
    ASSERT_EQ(std::system(("cd '" + d + "' && rawlog-edit --info -i fr1.rawlog >" + info + " 2>&1").c_str()), 0);
    const std::string text = readFile(info);
    EXPECT_NE(text.find("Found external storage directory: fr1_Images"), std::string::npos) << text;
    EXPECT_NE(text.find("Overall number of objects         : 737"), std::string::npos) << text;
  }
}

TEST(ImportTum, AMissingExternalImageIsOneLineNamingItAndNothingIsWritten) {
  LIGHTNAV_SKIP_WITHOUT_TUM(kTum);
  const std::string log = importSmall("import_missing", 3);
  const std::string dir = log.substr(0, log.rfind('/'));
  const std::string png = firstImage(dir + "/s_Images", "_INT.png");
  ASSERT_EQ(std::rename(png.c_str(), (png + ".gone").c_str()), 0);
  expectOneLine("track --rawlog " + log, dir + "/track", {png, "missing external intensity image", "s.rawlog: observation "});
  expectOneLine("export-tum " + log, dir + "/tum", {png, "missing external intensity image"});
  ASSERT_EQ(std::rename((png + ".gone").c_str(), png.c_str()), 0);

  const std::string bin = firstImage(dir + "/s_Images", "_RANGES.bin");
  ASSERT_EQ(std::remove(bin.c_str()), 0);
  expectOneLine("track --rawlog " + log, dir + "/track", {bin, "missing external range image", "s.rawlog: observation "});
}

TEST(ImportTum, ATruncatedExternalImageIsOneLineNamingItAndNothingIsWritten) {
  LIGHTNAV_SKIP_WITHOUT_TUM(kTum);
  const std::string log = importSmall("import_truncated", 3);
  const std::string dir = log.substr(0, log.rfind('/'));
  const std::string png = firstImage(dir + "/s_Images", "_INT.png");
  const std::string bytes = readFile(png);
  { std::ofstream(png, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2); }
  expectOneLine("track --rawlog " + log, dir + "/track", {png, "truncated PNG", "s.rawlog: observation "});
  expectOneLine("export-tum " + log, dir + "/tum", {png, "truncated PNG", "s.rawlog: observation "});
  { std::ofstream(png, std::ios::binary | std::ios::trunc) << bytes; }

  const std::string bin = firstImage(dir + "/s_Images", "_RANGES.bin");
  const std::string range = readFile(bin);
  { std::ofstream(bin, std::ios::binary | std::ios::trunc) << range.substr(0, range.size() / 2); }
  expectOneLine("track --rawlog " + log, dir + "/track", {bin, "damaged external range image", "s.rawlog: observation "});
}

TEST(ImportTum, TheActionsAndSensoryFramesLayoutReadsTheSame) {
  LIGHTNAV_SKIP_WITHOUT_TUM(kTum);
  const std::string log = importSmall("import_sf", 10);
  const std::string dir = log.substr(0, log.rfind('/'));
  // The same observations, hand-written as MRPT's older layout: an odometry action, then a sensory
  // frame, per frame; the external files are shared through a symlinked images folder.
  {
    lightnav::render::RawlogReader reader(log);
    mrpt::io::CFileGZOutputStream out(dir + "/sf.rawlog");
    auto archive = mrpt::serialization::archiveFrom(out);
    mrpt::obs::CSensoryFrame frame;
    auto flush = [&] {
      if (frame.size() == 0) return;
      mrpt::obs::CActionCollection actions;
      mrpt::obs::CActionRobotMovement2D move;
      move.computeFromOdometry(mrpt::poses::CPose2D(0, 0, 0), mrpt::obs::CActionRobotMovement2D::TMotionModelOptions());
      actions.insert(move);
      archive << actions << frame;
      frame.clear();
    };
    while (auto obs = reader.next()) {
      frame.insert(obs);
      if (obs->GetRuntimeClass()->className == std::string("CObservation3DRangeScan")) flush();
    }
    flush();
  }
  ASSERT_EQ(::symlink("s_Images", (dir + "/sf_Images").c_str()), 0);
  const CliResult a = runLightnav("track --rawlog " + log + " --out " + dir + "/obs");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const CliResult b = runLightnav("track --rawlog " + dir + "/sf.rawlog --out " + dir + "/sf");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(b.err.find("10 frames"), std::string::npos) << b.err;
  EXPECT_EQ(poses(dir + "/sf"), poses(dir + "/obs"));
  EXPECT_EQ(readFlatJson(dir + "/sf/metrics.json")["ate_rmse_m"], readFlatJson(dir + "/obs/metrics.json")["ate_rmse_m"]);
}

TEST(ImportTum, BadInputIsOneLineAndWritesNothing) {
  const std::string d = scratchDir("import_bad");
  expectOneLine("import-tum " + d + "/no_such_folder_fr1", d + "/x/out.rawlog", {"no_such_folder_fr1", "not a directory"});
  std::system(("mkdir -p '" + d + "/plain'").c_str());
  expectOneLine("import-tum " + d + "/plain", d + "/y/out.rawlog", {"cannot tell the camera"});
  expectOneLine("import-tum " + d + "/plain --camera fr1", d + "/z/out.rawlog", {"no rgbd_assoc.txt"});
  const CliResult r = runLightnav("import-tum " + d + "/plain");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out LOG.rawlog is required"), std::string::npos) << r.err;
  const CliResult h = runLightnav("import-tum --help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("usage: lightnav import-tum DIR --out LOG.rawlog"), std::string::npos) << h.out;
}
