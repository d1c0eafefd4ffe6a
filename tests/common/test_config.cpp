// The strict INI reader: syntax errors with line numbers, unknown keys with hints, typed values.
#include <gtest/gtest.h>

#include "error_message.h"
#include "lightnav/common/config.h"

using lightnav::Config;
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
