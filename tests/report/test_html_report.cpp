// The HTML reports as text: escaping of everything that comes from input, base64, the metrics table
// (every field, units), the parameters with overrides, bench.md's tables, and the footer hook.
#include <gtest/gtest.h>

#include <cmath>

#include "lightnav/common/config.h"
#include "lightnav/common/json_writer.h"
#include "lightnav/report/html_report.h"
#include "lightnav/studies/scenario_sections.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;
using namespace lightnav::report;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// A small valid scenario whose name and an algorithm value carry HTML metacharacters.
world::Scenario hostileScenario() {
  const std::string ini =
      "[scenario]\nname = lab<b>&co\nseed = 7\n"
      "[room]\nsize = 6 6\n"
      "[car]\nstart = -2 -2 0\n"
      "[target.t1]\npose = 2 2\n"
      "[planner.cbf]\nnote = <script>alert('x')</script>\n";
  // [planner.cbf] accepted unread: no real key takes free text, but the page must escape whatever a
  // configuration holds.
  const world::ScenarioSchema unread{{{"planner.cbf", "test", [](const world::Scenario&) {}}}, {}, {}};
  return world::scenarioFromConfig(Config::fromText(ini, "hostile.ini"), unread);
}

rig::RunResult runOf(const world::Scenario& s) {
  rig::RunResult r;
  r.scenario = s.name;
  r.target = "t<1>";  // names in a RunResult come from input too (section names are stricter)
  r.planner = "cbf";
  r.localization = "truth";
  r.local_planner = "none";
  r.goal_reached = false;
  r.reason = "collision";
  return r;
}

}  // namespace

TEST(HtmlEscape, EscapesTheFiveMetacharactersAndNothingElse) {
  EXPECT_EQ(htmlEscape("a<b>&\"c\"'d'"), "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39;");
  EXPECT_EQ(htmlEscape("plain text 1.5 m/s, ü"), "plain text 1.5 m/s, ü");
  EXPECT_EQ(htmlEscape("&amp;"), "&amp;amp;");  // already-escaped input is escaped again, not trusted
  EXPECT_EQ(htmlEscape(""), "");
}

TEST(Base64, MatchesRfc4648TestVectors) {
  EXPECT_EQ(base64Encode(""), "");
  EXPECT_EQ(base64Encode("f"), "Zg==");
  EXPECT_EQ(base64Encode("fo"), "Zm8=");
  EXPECT_EQ(base64Encode("foo"), "Zm9v");
  EXPECT_EQ(base64Encode("foob"), "Zm9vYg==");
  EXPECT_EQ(base64Encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64Encode("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64Encode(std::string("\x00\xff\xfe", 3)), "AP/+");  // bytes above 127 are not sign-extended
}

TEST(MetricUnit, NamesTheUnitOfEachKindOfField) {
  EXPECT_EQ(metricUnit("time_to_goal_s"), "s");
  EXPECT_EQ(metricUnit("plan_time_ms"), "ms");
  EXPECT_EQ(metricUnit("path_length_m"), "m");
  EXPECT_EQ(metricUnit("reloc_error_deg"), "deg");
  EXPECT_EQ(metricUnit("max_abs_omega"), "rad/s");
  EXPECT_EQ(metricUnit("min_h"), "m\u00b2");
  EXPECT_EQ(metricUnit("collisions"), "");
  EXPECT_EQ(metricUnit("goal_reached"), "");
}

TEST(RunReportHtml, EscapesInputEverywhereAndListsEveryMetric) {
  const world::Scenario s = hostileScenario();
  const rig::RunResult r = runOf(s);
  JsonObject m;
  m.add("scenario", r.scenario).add("goal_reached", false).add("reason", "collision").add("min_h", 0.25)
      .add("time_to_goal_s", std::nan("")).add("label", "say \"hi\"");
  const std::string html = runReportHtml(s, r, m, {{"a<b>.png", "caption & more", std::string("\x89PNG", 4)}});

  // No raw markup from input anywhere; the escaped forms are there.
  EXPECT_EQ(html.find("lab<b>"), std::string::npos);
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_EQ(html.find("t<1>"), std::string::npos);
  EXPECT_NE(html.find("lab&lt;b&gt;&amp;co"), std::string::npos);
  EXPECT_NE(html.find("note = &lt;script&gt;alert(&#39;x&#39;)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(html.find("caption &amp; more"), std::string::npos);
  EXPECT_EQ(count(html, "<script>"), 2u);  // only the report's own: the replay's and the footer's

  // One row per field, in order, strings without JSON quotes (but escaped), units alongside.
  EXPECT_EQ(count(html, "<tr id=\"metric-"), m.fields().size());
  EXPECT_NE(html.find("<tr id=\"metric-goal_reached\"><td>goal_reached</td><td class=\"value\">false</td><td></td></tr>"),
            std::string::npos);
  EXPECT_NE(html.find("<tr id=\"metric-reason\"><td>reason</td><td class=\"value\">collision</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"value\">0.25</td><td>m\u00b2</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"value\">null</td><td>s</td>"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"value\">say &quot;hi&quot;</td>"), std::string::npos);
  EXPECT_LT(html.find("metric-scenario"), html.find("metric-label"));

  // Outcome, the figure as a data URI, the footer the script fills in.
  EXPECT_NE(html.find("class=\"outcome fail\">goal not reached (reason: collision)"), std::string::npos);
  EXPECT_NE(html.find("src=\"data:image/png;base64,iVBORw==\""), std::string::npos);
  EXPECT_NE(html.find("id=\"figures-status\""), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);  // self-contained: nothing to fetch
}

TEST(RunReportHtml, ShowsTheParametersWithOverridesApplied) {
  world::Scenario s = studies::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini",
                                          {{"run", "max_time", "42"}, {"planner.apf", "k_att", "3.5"}});
  const std::string ini = effectiveScenarioIni(s);
  EXPECT_NE(ini.find("[run]"), std::string::npos);
  EXPECT_NE(ini.find("max_time = 42\n"), std::string::npos);
  EXPECT_NE(ini.find("[planner.apf]\nk_att = 3.5\n"), std::string::npos);
  EXPECT_NE(ini.find("[target.t0]"), std::string::npos);
  // The text reads back into the same scenario (comments and all).
  const world::Scenario back = world::scenarioFromConfig(Config::fromText(ini, "report"), studies::scenarioSchema());
  EXPECT_EQ(back.run.max_time, 42);
  EXPECT_EQ(back.obstacles.size(), s.obstacles.size());
  EXPECT_EQ(back.config.value("planner.apf", "k_att"), "3.5");
}

TEST(MarkdownToHtml, TurnsHeadingsParagraphsAndPipeTablesIntoHtml) {
  const std::string md =
      "# lightnav bench\n\n4 runs over 1 scenario(s).\nSecond line.\n\n## Per planner\n\n"
      "| planner | success | time <s> |\n|---|---|---|\n| cbf | 2/2 | 1.5 |\n| a&b | 0/2 | - |\n";
  const std::string html = markdownToHtml(md);
  EXPECT_NE(html.find("<h1>lightnav bench</h1>"), std::string::npos);
  EXPECT_NE(html.find("<p>4 runs over 1 scenario(s). Second line.</p>"), std::string::npos);
  EXPECT_NE(html.find("<h2>Per planner</h2>"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>planner</th><th>success</th><th>time &lt;s&gt;</th></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>cbf</td><td>2/2</td><td>1.5</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr><td>a&amp;b</td><td>0/2</td><td>-</td></tr>"), std::string::npos);
  EXPECT_EQ(html.find("---"), std::string::npos);  // the separator row is not a data row
  EXPECT_EQ(count(html, "<table>"), 1u);
}

TEST(BenchReportHtml, EmbedsTheFiguresItIsGiven) {
  const std::string md = "# lightnav bench\n\n| planner | success |\n|---|---|\n| cbf | 1/1 |\n";
  const std::string with = benchReportHtml(md, {{"compare.png", "panels", "PNGDATA"}});
  const std::string without = benchReportHtml(md, {});
  EXPECT_NE(with.find("src=\"data:image/png;base64," + base64Encode("PNGDATA") + "\""), std::string::npos);
  EXPECT_EQ(without.find("<img"), std::string::npos);
  EXPECT_NE(without.find("<td>cbf</td><td>1/1</td>"), std::string::npos);
}
