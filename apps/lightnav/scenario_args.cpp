#include "scenario_args.h"

#include <algorithm>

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
      {"threads", true, false, "N: threads of the loop and the renderer (overrides [run] threads and [render] threads; "
                               "0 = one per core, 1 = one thread; the same results)"},
      {"set", true, true, "SECTION.KEY=VALUE: override any scenario key (repeatable)"},
  };
}


world::Scenario withOverrides(const world::Scenario& s, const Args& args) { return withSettings(s, args.values("set")); }

world::Scenario withSettings(const world::Scenario& s, const std::vector<std::string>& settings) {
  if (settings.empty()) return s;
  Config cfg = Config::fromText(world::scenarioToIni(s), s.source);
  for (const auto& o : settings) {
    const auto ov = world::parseOverride(o);
    cfg.set(ov.section, ov.key, ov.value);
  }
  return world::scenarioFromConfig(cfg, studies::scenarioSchema());
}

std::vector<world::Scenario> sweepVariants(const world::Scenario& s, const Args& args, const std::string& command) {
  // Each sweep's key and values, checked before any scenario is built.
  struct Sweep {
    world::ConfigOverride key;
    std::vector<std::string> values;
  };
  std::vector<Sweep> sweeps;
  for (const auto& text : args.values("sweep")) {
    Sweep w{world::parseOverride(text), {}};
    w.values = commaList(w.key.value);
    if (w.values.empty()) throw Error(command + ": --sweep " + text + ": no value (expected SECTION.KEY=V1,V2,...)");
    sweeps.push_back(std::move(w));
  }
  if (sweeps.empty()) return {s};
  std::vector<std::vector<std::size_t>> combos{{}};  // value indices, one per sweep
  for (const Sweep& w : sweeps) {
    std::vector<std::vector<std::size_t>> next;
    for (const auto& c : combos)
      for (std::size_t i = 0; i < w.values.size(); ++i) {
        next.push_back(c);
        next.back().push_back(i);
      }
    combos = std::move(next);
  }
  std::vector<world::Scenario> out;
  for (const auto& c : combos) {
    Config cfg = s.config;
    std::string name = s.name;
    for (std::size_t k = 0; k < sweeps.size(); ++k) {
      const world::ConfigOverride& key = sweeps[k].key;
      const std::string& v = sweeps[k].values[c[k]];
      cfg.set(key.section, key.key, v);
      std::string shown = v;
      std::replace(shown.begin(), shown.end(), ' ', '_');
      name += "@" + key.section + "." + key.key + "=" + shown;
    }
    cfg.set("scenario", "name", name);
    out.push_back(world::scenarioFromConfig(cfg, studies::scenarioSchema()));
  }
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
      {"threads", {"run", "threads", ""}},
      {"threads", {"render", "threads", ""}},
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
