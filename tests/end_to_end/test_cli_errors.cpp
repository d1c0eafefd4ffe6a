// Bad input of every kind: one clear line naming file, section and key; exit 2; nothing written.
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/resource.h>

#include <algorithm>
#include <fstream>

#include "cli_runner.h"

using namespace lightnav::testutil;

namespace {

const std::string kSource = LIGHTNAV_SOURCE_DIR;
const std::string kCorpus = kSource + "/tests/data/malformed";

std::vector<std::string> corpusFiles() {
  std::vector<std::string> files;
  if (DIR* d = ::opendir(kCorpus.c_str())) {
    while (const dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 4 && n.substr(n.size() - 4) == ".ini") files.push_back(kCorpus + "/" + n);
    }
    ::closedir(d);
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The expected message fragment, from the file's first line "; expect: ...".
std::string expectedFragment(const std::string& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  const std::string tag = "; expect: ";
  return first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : "";
}

void expectCleanFailure(const CliResult& r, const std::string& mustContain, const std::string& outDir, const std::string& what) {
  EXPECT_EQ(r.exit_code, 2) << what << "\n" << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << what << ": not one line:\n" << r.err;
  EXPECT_EQ(r.err.rfind("lightnav: error: ", 0), 0u) << what << "\n" << r.err;
  EXPECT_NE(r.err.find(mustContain), std::string::npos) << what << ": expected '" << mustContain << "' in\n" << r.err;
  EXPECT_EQ(r.err.find("backtrace"), std::string::npos) << what;
  EXPECT_TRUE(r.out.empty()) << what;
  EXPECT_FALSE(pathExists(outDir)) << what << ": output written";
}

}  // namespace

TEST(CliErrors, MalformedScenarioCorpus) {
  const auto files = corpusFiles();
  ASSERT_GE(files.size(), 20u);
  const std::string dir = scratchDir("corpus");
  for (const auto& f : files) {
    const std::string frag = expectedFragment(f);
    ASSERT_FALSE(frag.empty()) << f << " has no '; expect:' line";
    const std::string out = dir + "/out";
    for (const char* cmd : {"run", "plan"}) {
      const CliResult r = runLightnav(std::string(cmd) + " '" + f + "' --out '" + out + "'");
      expectCleanFailure(r, frag, out, f);
      EXPECT_NE(r.err.find(f), std::string::npos) << "the message names the file: " << r.err;
    }
  }
}

TEST(CliErrors, UnreadableAndNonTextFiles) {
  const std::string dir = scratchDir("files");
  const std::string out = dir + "/out";
  expectCleanFailure(runLightnav("run " + dir + "/missing.ini --out " + out), "missing.ini: cannot open: no such file", out, "missing");
  expectCleanFailure(runLightnav("run " + dir + " --out " + out), "not a regular file", out, "directory");
  std::ofstream(dir + "/empty.ini").close();
  expectCleanFailure(runLightnav("run " + dir + "/empty.ini --out " + out), "empty.ini: [room] size: missing", out, "empty");
  {
    std::ofstream g(dir + "/garbage.ini", std::ios::binary);
    for (int i = 0; i < 4096; ++i) g.put(char((i * 7919 + 13) % 256));
  }
  expectCleanFailure(runLightnav("run " + dir + "/garbage.ini --out " + out), "not a text INI file", out, "binary");
}

TEST(CliErrors, BadFlagsAndOverrides) {
  const std::string room = kSource + "/scenarios/paper_room.ini";
  const std::string dir = scratchDir("flags");
  const std::string out = dir + "/out";
  expectCleanFailure(runLightnav("run " + room + " --targte t0 --out " + out), "did you mean '--target'?", out, "flag typo");
  expectCleanFailure(runLightnav("run " + room + " --target t9 --out " + out), "--target t9: no such target", out, "target");
  expectCleanFailure(runLightnav("run " + room + " --planner astar --out " + out), "[run] planner: 'astar'", out, "planner");
  expectCleanFailure(runLightnav("run " + room + " --seed -3 --out " + out), "[scenario] seed", out, "seed");
  expectCleanFailure(runLightnav("run " + room + " --set car.v_max=-1 --out " + out), "[car] v_max", out, "set value");
  expectCleanFailure(runLightnav("run " + room + " --set carvmax --out " + out), "expected SECTION.KEY=VALUE", out, "set syntax");
  expectCleanFailure(runLightnav("run " + room + " --set car.wheels=4 --out " + out), "[car] wheels: unknown key", out, "set key");
  expectCleanFailure(runLightnav("run " + room + " --set teb.linear_solver=ma27 --out " + out), "[teb] linear_solver", out, "teb value");
  expectCleanFailure(runLightnav("run " + room + " --set teb.wobble=1 --out " + out), "[teb] wobble: unknown key", out, "teb key");
  expectCleanFailure(runLightnav("run " + room + " --target"), "needs a value", out, "missing value");
  expectCleanFailure(runLightnav("drive " + room), "unknown subcommand 'drive'", out, "subcommand");
  std::ofstream(dir + "/file").put('x');
  expectCleanFailure(runLightnav("run " + room + " --out " + dir + "/file/sub"), "is not a directory", dir + "/file/sub", "out is a file");
}

TEST(CliErrors, HelpAndVersion) {
  const CliResult h = runLightnav("--help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("run SCENARIO.ini"), std::string::npos);
  const CliResult rh = runLightnav("run --help");
  EXPECT_EQ(rh.exit_code, 0);
  EXPECT_NE(rh.out.find("--set"), std::string::npos);
  EXPECT_EQ(runLightnav("--version").exit_code, 0);
  EXPECT_EQ(runLightnav("").exit_code, 2);
}

// Rawlogs MRPT 2.5's deserialiser crashes on (a null pointer read, an impossible allocation written
// through, libjpeg's exit(); docs/RELIABILITY.md "Bugs found" 2): the test read in a child process
// (render::probeRawlog) makes each one line and exit 2, with nothing written, for track and export-tum.
// A sensory frame declaring billions of observations: MRPT allocates them before reading (25 s and
// 3 GB before the short read showed). The test read's address-space cap (render/rawlog_probe.h)
// makes the allocation fail within 1 GiB more than the process had. Not under AddressSanitizer,
// where the cap is not set.
TEST(CliErrors, ARawlogDeclaringAHugeCountIsRejectedWithinTheTestReadsMemoryCap) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the test read sets no address-space cap under AddressSanitizer";
#endif
  const std::string dir = scratchDir("huge-count");
  const std::string out = dir + "/out";
  const std::string f = kSource + "/tests/fuzz/known_mrpt_crashes/sensory_frame_huge_count.rawlog";
  const CliResult r = runLightnav("track --rawlog '" + f + "' --out '" + out + "'");
  expectCleanFailure(r, "the object declares an impossible size", out, "track --rawlog " + f);
  rusage usage{};
  ASSERT_EQ(::getrusage(RUSAGE_CHILDREN, &usage), 0);
  EXPECT_LT(usage.ru_maxrss, 1600L * 1024) << "peak resident KB of the lightnav processes";  // 3 GB without the cap
}

TEST(CliErrors, RawlogsThatCrashMrptAreOneLineErrors) {
  const std::string dir = scratchDir("mrpt-crashes");
  const std::string out = dir + "/out";
  const std::vector<std::string> files = {
      kSource + "/tests/fuzz/known_mrpt_crashes/action_collection_null.rawlog",
      kSource + "/tests/fuzz/known_mrpt_crashes/action_movement2d_null_pdf.rawlog",
      kSource + "/tests/fuzz/known_mrpt_crashes/jpeg_image_exit.rawlog",
      kSource + "/tests/fuzz/corpus/rawlog/huge_range_image.rawlog"};
  for (const auto& f : files) {
    for (const std::string& cmd : {std::string("track --rawlog "), std::string("export-tum ")}) {
      const CliResult r = runLightnav(cmd + "'" + f + "' --out '" + out + "'");
      expectCleanFailure(r, "damaged rawlog: MRPT's reader", out, cmd + f);
      EXPECT_NE(r.err.find(f), std::string::npos) << "the message names the file: " << r.err;
    }
  }
}
