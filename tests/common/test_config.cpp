// The strict INI reader: syntax errors with line numbers, unknown keys with hints, typed values, and
// the effective settings it writes back.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "error_message.h"
#include "lightnav/common/config.h"
#include "lightnav/common/text.h"

using lightnav::Config;
using lightnav::ConfigSection;
using lightnav::formatNumberExact;
using lightnav::NumberRule;
using lightnav::test::errorMessageOf;

TEST(Config, ReadsSectionsKeysAndStripsComments) {
  const Config c = Config::fromText("; top\n[room]\nsize = 10 8 ; comment\n# other\n[car]\nv_max=0.4\n", "x.ini");
  EXPECT_EQ(c.sections(), (std::vector<std::string>{"room", "car"}));
  EXPECT_EQ(c.value("room", "size"), "10 8");
  auto room = c.section("room");
  const auto size = room.requiredNumbers("size", 2, 2, "x y");
  EXPECT_DOUBLE_EQ(size[0], 10);
  EXPECT_DOUBLE_EQ(size[1], 8);
  room.rejectUnreadKeys();  // everything was read: no throw
}

TEST(Config, SyntaxErrorsNameFileAndLine) {
  EXPECT_NE(errorMessageOf([] { Config::fromText("[room]\nthis is not ini\n", "a.ini"); }).find("a.ini:2:"), std::string::npos);
  EXPECT_NE(errorMessageOf([] { Config::fromText("size = 1\n", "a.ini"); }).find("before any [section]"), std::string::npos);
  EXPECT_NE(errorMessageOf([] { Config::fromText("[room]\nsize=1\nsize=2\n", "a.ini"); }).find("set twice"), std::string::npos);
  EXPECT_NE(errorMessageOf([] { Config::fromText("[Room]\n", "a.ini"); }).find("bad section name"), std::string::npos);
  EXPECT_NE(errorMessageOf([] { Config::fromText(std::string("[room]\0\x01\x02", 9), "a.ini"); }).find("binary"), std::string::npos);
}

TEST(Config, UnknownKeySuggestsTheClosestKnownOne) {
  const Config c = Config::fromText("[car]\nv_mx = 0.3\n", "c.ini");
  auto car = c.section("car");
  car.number("v_max", 0.5);
  const std::string msg = errorMessageOf([&] { car.rejectUnreadKeys(); });
  EXPECT_NE(msg.find("c.ini: [car] v_mx: unknown key (did you mean 'v_max'?)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 2"), std::string::npos) << msg;
}

TEST(Config, TypedReadersRejectBadValues) {
  const Config c = Config::fromText("[s]\na = abc\nb = 1 2 3\nc = -1\nd = maybe\ne = fast\nf = 1.5\n", "s.ini");
  auto s = c.section("s");
  EXPECT_NE(errorMessageOf([&] { s.number("a", 0); }).find("'abc' is not a number"), std::string::npos);
  EXPECT_NE(errorMessageOf([&] { s.numbers("b", {}, 2, 2, "x y"); }).find("expected 2 numbers: x y"), std::string::npos);
  EXPECT_NE(errorMessageOf([&] { s.number("c", 0, NumberRule::positiveValue()); }).find("expected a value > 0"), std::string::npos);
  EXPECT_NE(errorMessageOf([&] { s.flag("d", false); }).find("expected true or false"), std::string::npos);
  EXPECT_NE(errorMessageOf([&] { s.choice("e", "cbf", {"cbf", "apf"}); }).find("expected cbf | apf"), std::string::npos);
  EXPECT_NE(errorMessageOf([&] { s.integer("f", 0, 0, 10); }).find("not an integer"), std::string::npos);
  EXPECT_DOUBLE_EQ(s.number("missing", 4.5), 4.5);
}

TEST(Config, SetOverridesAndAddsKeys) {
  Config c = Config::fromText("[car]\nv_max = 0.5\n", "c.ini");
  c.set("car", "v_max", "0.3");
  c.set("run", "planner", "apf");
  EXPECT_EQ(c.value("car", "v_max"), "0.3");
  EXPECT_TRUE(c.hasSection("run"));
  EXPECT_EQ(c.value("run", "planner"), "apf");
}

TEST(Config, UnknownSectionSuggestsPrefixedName) {
  const Config c = Config::fromText("[obstacel.a]\ncenter = 1 1\n", "r.ini");
  const std::string msg = errorMessageOf([&] { c.rejectUnknownSections({"room"}, {"obstacle."}); });
  EXPECT_NE(msg.find("did you mean 'obstacle.a'?"), std::string::npos) << msg;
}

TEST(Config, MissingFileIsAnError) {
  EXPECT_NE(errorMessageOf([] { Config::fromFile("/nonexistent/x.ini"); }).find("no such file"), std::string::npos);
  EXPECT_NE(errorMessageOf([] { Config::fromFile("/tmp"); }).find("not a regular file"), std::string::npos);
}

TEST(Config, EffectiveHoldsEveryKeyReadWithTheValueUsed) {
  Config cfg = Config::fromText("[a]\nx = 2.50\nlist = 1  2 3\n", "t.ini");
  ConfigSection a = cfg.section("a");
  EXPECT_EQ(a.number("x", 1.0), 2.5);
  EXPECT_EQ(a.number("y", 0.1), 0.1);  // a default
  EXPECT_EQ(a.numbers("list", {}, 0, 5, "xs").size(), 3u);
  ConfigSection b = cfg.section("b");  // a section the file does not have
  EXPECT_TRUE(b.flag("on", true));
  EXPECT_EQ(b.text("name", "car"), "car");
  EXPECT_EQ(b.integer("n", 7, 0, 10), 7);
  const Config e = cfg.effective();
  EXPECT_EQ(e.sections(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(e.keys("a"), (std::vector<std::string>{"x", "y", "list"}));
  EXPECT_EQ(e.value("a", "x"), "2.5");
  EXPECT_EQ(e.value("a", "y"), "0.1");
  EXPECT_EQ(e.value("a", "list"), "1 2 3");
  EXPECT_EQ(e.value("b", "on"), "true");
  EXPECT_EQ(e.value("b", "name"), "car");
  EXPECT_EQ(e.value("b", "n"), "7");
  EXPECT_EQ(e.toText(), "[a]\nx = 2.5\ny = 0.1\nlist = 1 2 3\n\n[b]\non = true\nname = car\nn = 7\n");
}

TEST(Config, EffectiveTextReadsBackToTheSameValues) {
  // Reading the written text again gives the same doubles and the same text (a fixed point).
  Config cfg;
  ConfigSection s = cfg.section("s");
  const double third = 1.0 / 3, deg = 45 * 3.14159265358979323846 / 180;
  s.number("third", third);
  s.numbers("pose", {-4, 1e-7, deg}, 3, 3, "x y yaw");
  const std::string text = cfg.effective().toText({"a header line"});
  EXPECT_EQ(text.rfind("; a header line\n", 0), 0u);
  Config again = Config::fromText(text, "again.ini");
  ConfigSection t = again.section("s");
  EXPECT_EQ(t.number("third", 0), third);
  EXPECT_EQ(t.numbers("pose", {}, 3, 3, "x y yaw"), (std::vector<double>{-4, 1e-7, deg}));
  EXPECT_EQ(again.effective().toText({"a header line"}), text);
}

TEST(Config, ASetAfterAReadIsReadAnew) {
  Config cfg;
  cfg.section("v").flag("loop", false);
  cfg.set("v", "loop", "true");
  EXPECT_FALSE(cfg.effective().has("v", "loop"));  // the earlier read no longer holds
  cfg.section("v").flag("loop", false);
  EXPECT_EQ(cfg.effective().value("v", "loop"), "true");
}

TEST(Text, ExactNumbersAreShortestAndReadBackExactly) {
  EXPECT_EQ(formatNumberExact(0.1), "0.1");
  EXPECT_EQ(formatNumberExact(120), "120");
  EXPECT_EQ(formatNumberExact(-4), "-4");
  EXPECT_EQ(formatNumberExact(1e-7), "1e-07");
  std::uint64_t state = 12345;
  for (int i = 0; i < 2000; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double v = (double(state >> 11) / double(1ull << 53) - 0.5) * std::pow(10.0, int(state % 13) - 6);
    const std::string t = formatNumberExact(v);
    EXPECT_EQ(std::strtod(t.c_str(), nullptr), v) << t;
    EXPECT_LE(t.size(), 24u) << t;
  }
}
