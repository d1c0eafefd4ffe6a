// docs/scenario-format.md and the loader agree: every key the loader accepts (its readers' effective
// settings over scenarios that use every optional key) is documented under its section, and every
// documented key is one the loader accepts.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "lightnav/studies/scenario_sections.h"

using namespace lightnav;

namespace {

using Keys = std::map<std::string, std::set<std::string>>;  // section -> keys

std::string scenario(const std::string& name) { return std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/" + name; }

// [obstacle.table_c] -> [obstacle.NAME]
std::string sectionKind(const std::string& section) {
  for (const char* family : {"obstacle.", "target."})
    if (section.rfind(family, 0) == 0) return std::string(family) + "NAME";
  return section;
}

void addEffective(Keys& keys, const world::Scenario& s) {
  const Config e = s.config.effective();
  for (const auto& sec : e.sections())
    for (const auto& k : e.keys(sec)) keys[sectionKind(sec)].insert(k);
}

// The keys the loader accepts: what its readers read over scenarios that between them set every
// optional key (a moving obstacle, a target with a heading, every fault).
Keys acceptedKeys() {
  Keys keys;
  addEffective(keys, studies::loadScenario(scenario("paper_room.ini")));
  addEffective(keys, studies::loadScenario(scenario("paper_room_moving.ini")));
  addEffective(keys, studies::loadScenario(scenario("paper_room.ini"),
                                           {{"faults", "drop_window", "1 2"},
                                            {"faults", "blur_window", "0 1"},
                                            {"faults", "kidnap_time", "5"},
                                            {"faults", "kidnap_pose", "-4 -3 0"},
                                            {"target.t1", "pose", "1.5 -1.5 90"}}));
  return keys;
}

// Every backquoted name in the first cell of the tables under each "## [section]" heading.
Keys documentedKeys() {
  std::ifstream in(std::string(LIGHTNAV_SOURCE_DIR) + "/docs/scenario-format.md");
  const std::regex heading(R"(^## \[([a-z0-9_.A-Z]+)\])"), name("`([a-z0-9_]+)`");
  Keys keys;
  std::string line, section;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, heading)) {
      section = m[1];
      keys[section];
      continue;
    }
    if (section.empty() || line.rfind("| `", 0) != 0) continue;
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    for (std::sregex_iterator it(first.begin(), first.end(), name), end; it != end; ++it) keys[section].insert((*it)[1]);
  }
  return keys;
}

}  // namespace

TEST(ScenarioFormatDoc, EveryAcceptedKeyIsDocumentedAndEveryDocumentedKeyIsAccepted) {
  const Keys accepted = acceptedKeys(), documented = documentedKeys();
  ASSERT_GT(documented.size(), 10u);
  for (const auto& [section, ks] : accepted) {
    const auto doc = documented.find(section);
    if (doc == documented.end()) {
      ADD_FAILURE() << "[" << section << "] is not documented in docs/scenario-format.md";
      continue;
    }
    for (const auto& k : ks) EXPECT_TRUE(doc->second.count(k)) << "[" << section << "] " << k << " is not documented";
  }
  for (const auto& [section, ks] : documented) {
    const auto acc = accepted.find(section);
    if (acc == accepted.end()) {
      ADD_FAILURE() << "docs/scenario-format.md documents [" << section << "], which the loader does not read";
      continue;
    }
    for (const auto& k : ks) EXPECT_TRUE(acc->second.count(k)) << "docs/scenario-format.md documents [" << section << "] " << k << ", which the loader does not accept";
  }
}
