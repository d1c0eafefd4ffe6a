#include "scenario_args.h"

#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/studies/scenario_sections.h"
#include "lightnav/world/scenario_loader.h"
#include "lightnav/world/scenario_writer.h"

namespace lightnav::cli {

std::vector<OptionSpec> scenarioOptionSpecs() {
  return {
      {"target", true, false, "target name, or 'all' (default: [run] target, else the first [target.NAME])"},
      {"planner", true, false, "cbf | apf | voronoi (overrides [run] planner)"},
      {"localization", true, false, "truth | vslam (overrides [run] localization)"},
      {"local-planner", true, false, "teb | none (overrides [run] local_planner)"},
      {"seed", true, false, "N (overrides [scenario] seed)"},
      {"set", true, true, "SECTION.KEY=VALUE: override any scenario key (repeatable)"},
  };
}


world::Scenario withOverrides(const world::Scenario& s, const Args& args) {
  if (args.values("set").empty()) return s;
  Config cfg = Config::fromText(world::scenarioToIni(s), s.source);
  for (const auto& o : args.values("set")) {
    const auto ov = world::parseOverride(o);
    cfg.set(ov.section, ov.key, ov.value);
  }
  return world::scenarioFromConfig(cfg, studies::scenarioSchema());
}

world::Scenario loadScenarioFromArgs(const std::string& path, const Args& args, bool shorthands) {
  std::vector<world::ConfigOverride> overrides;
  for (const auto& s : args.values("set")) overrides.push_back(world::parseOverride(s));
  const std::pair<const char*, world::ConfigOverride> shorthandFlags[] = {
      {"planner", {"run", "planner", ""}},
      {"localization", {"run", "localization", ""}},
      {"local-planner", {"run", "local_planner", ""}},
      {"seed", {"scenario", "seed", ""}},
  };
  for (auto [flag, o] : shorthandFlags) {
    if (!shorthands) break;
    if (const auto v = args.value(flag)) {
      o.value = *v;
      overrides.push_back(o);
    }
  }
  return studies::loadScenario(path, overrides);
}

std::vector<std::string> selectTargets(const world::Scenario& s, const Args& args) {
  const auto t = args.value("target");
  std::vector<std::string> names;
  for (const auto& target : s.targets) names.push_back(target.name);
  if (!t) return {s.run.target.empty() ? names.front() : s.run.target};
  if (*t == "all") return names;
  if (!s.findTarget(*t)) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw Error(s.source + ": --target " + *t + ": no such target" + didYouMeanHint(*t, names) +
                " (expected all or one of " + list + ")");
  }
  return {*t};
}

}  // namespace lightnav::cli
