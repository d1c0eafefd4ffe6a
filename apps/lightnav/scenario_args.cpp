#include "scenario_args.h"

#include "lightnav/common/error.h"
#include "lightnav/common/text.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/render/render_options.h"
#include "lightnav/mapping/mapping_options.h"
#include "lightnav/nav/local_obstacle_layer.h"
#include "lightnav/studies/mapping_route.h"
#include "lightnav/nav/local_planner.h"
#include "lightnav/vslam/tracker_options.h"
#include "lightnav/world/scenario_loader.h"
#include "lightnav/world/scenario_writer.h"

namespace lightnav::cli {

std::vector<OptionSpec> scenarioOptionSpecs() {
  return {
      {"target", true, false, "target name, or 'all' (default: the first [target.NAME])"},
      {"planner", true, false, "cbf | apf | voronoi (overrides [run] planner)"},
      {"localization", true, false, "truth | vslam (overrides [run] localization)"},
      {"local-planner", true, false, "teb | none (overrides [run] local_planner)"},
      {"seed", true, false, "N (overrides [scenario] seed)"},
      {"set", true, true, "SECTION.KEY=VALUE: override any scenario key (repeatable)"},
  };
}

namespace {
// Validates the algorithm sections of a loaded scenario.
void validateAlgorithmSections(const world::Scenario& s) {
  nav::LocalPlannerRegistry::builtin().requireKnown(s.config, s.run.local_planner);
  planning::validatePlannerSections(s.config);
  render::RenderOptions::fromConfig(s.config);
  vslam::TrackerOptions::load(s.config);
  {  // [mapping]: the drive's route keys, then every mapping algorithm's (unknown keys rejected)
    ConfigSection mappingSection = s.config.section("mapping");
    studies::MappingRouteOptions::readFrom(mappingSection, s);
    mapping::MappingOptions::loadFrom(mappingSection);
  }
  nav::LocalPlannerRegistry::builtin().validateSections(s.config);  // [teb] and [teb_controller]
  nav::LocalObstacleLayerOptions::load(s.config);
}
}  // namespace

world::Scenario withOverrides(const world::Scenario& s, const Args& args) {
  if (args.values("set").empty()) return s;
  Config cfg = Config::fromText(world::scenarioToIni(s), s.source);
  for (const auto& o : args.values("set")) {
    const auto ov = world::parseOverride(o);
    cfg.set(ov.section, ov.key, ov.value);
  }
  world::Scenario out = world::scenarioFromConfig(cfg);
  validateAlgorithmSections(out);
  return out;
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
  world::Scenario s = world::loadScenario(path, overrides);
  validateAlgorithmSections(s);
  return s;
}

std::vector<std::string> selectTargets(const world::Scenario& s, const Args& args) {
  const auto t = args.value("target");
  std::vector<std::string> names;
  for (const auto& target : s.targets) names.push_back(target.name);
  if (!t) return {names.front()};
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
