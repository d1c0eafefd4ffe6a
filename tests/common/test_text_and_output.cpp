// Text helpers, reproducible number formatting, JSON/CSV writers, atomic files and the seeded RNG.
#include <gtest/gtest.h>

#include <fstream>
#include <cmath>
#include <sstream>
#include <unistd.h>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/csv_writer.h"
#include "lightnav/common/json_writer.h"
#include "lightnav/common/random.h"
#include "lightnav/common/text.h"

using namespace lightnav;

TEST(Text, ParseNumbersStrictly) {
  EXPECT_EQ(parseDouble(" 1.5 "), 1.5);
  EXPECT_FALSE(parseDouble("1.5x"));
  EXPECT_FALSE(parseDouble("nan"));
  EXPECT_FALSE(parseDouble(""));
  EXPECT_EQ(parseInteger("42"), 42);
  EXPECT_FALSE(parseInteger("4.2"));
  EXPECT_EQ(splitFields("1, 2\t3"), (std::vector<std::string>{"1", "2", "3"}));
}

TEST(Text, ContentLinesSkipBlanksAndCommentsAndKeepLineNumbers) {
  std::vector<std::pair<int, std::string>> seen;
  forEachContentLine("# header\r\n  a b \r\n\n\t\n  # indented comment\nlast", [&](int n, const std::string& line) {
    seen.emplace_back(n, line);
  });
  const std::vector<std::pair<int, std::string>> expected{{2, "a b"}, {6, "last"}};
  EXPECT_EQ(seen, expected);
}

TEST(Text, DidYouMeanOnlyForCloseWords) {
  EXPECT_EQ(closestMatch("plnner", {"planner", "seed"}), "planner");
  EXPECT_EQ(closestMatch("zzzzzz", {"planner", "seed"}), "");
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(editDistance("szie", "size"), 1u);  // an adjacent swap is one edit
  EXPECT_EQ(closestMatch("szie", {"size", "wall_height"}), "size");
}

TEST(Json, KeepsOrderAndWritesNonFiniteAsNull) {
  JsonObject j;
  j.add("b", 1.25).add("a", true).add("s", "q\"x").add("n", std::nan(""));
  EXPECT_EQ(j.str(), "{\n  \"b\": 1.25,\n  \"a\": true,\n  \"s\": \"q\\\"x\",\n  \"n\": null\n}\n");
}

TEST(Csv, QuotesAndChecksRowWidth) {
  CsvTable t({"a", "b"});
  t.row().cell(1.0).cell(std::string("x,y"));
  EXPECT_EQ(t.str(), "a,b\n1,\"x,y\"\n");
  t.row().cell(2.0);
  EXPECT_THROW(t.str(), std::logic_error);
}

TEST(AtomicFile, WritesCompleteFileAndLeavesNoTemporary) {
  const std::string dir = "/tmp/lightnav_atomic_" + std::to_string(::getpid());
  makeDirectories(dir + "/a/b");
  const std::string path = dir + "/a/b/f.txt";
  writeFileAtomically(path, "hello");
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), "hello");
  EXPECT_NE(::access(temporaryPathFor(path).c_str(), F_OK), 0);
}

TEST(Random, SameSeedSameSequenceAndStreamsDiffer) {
  Random a(7), b(7), c(8);
  for (int i = 0; i < 100; ++i) {
    const double x = a.uniform();
    EXPECT_EQ(x, b.uniform());
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  EXPECT_NE(Random(7).nextU64(), c.nextU64());
  EXPECT_NE(Random(7).split(1).nextU64(), Random(7).split(2).nextU64());
  // Normal draws: sample mean and deviation close to the parameters.
  Random n(3);
  double s = 0, s2 = 0;
  const int N = 20000;
  for (int i = 0; i < N; ++i) {
    const double x = n.normal(2.0, 0.5);
    s += x;
    s2 += x * x;
  }
  const double mean = s / N, sd = std::sqrt(s2 / N - mean * mean);
  EXPECT_NEAR(mean, 2.0, 0.02);
  EXPECT_NEAR(sd, 0.5, 0.02);
}
