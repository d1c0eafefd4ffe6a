#pragma once
// Loads a scenario INI file strictly (docs/scenario-format.md): unknown sections or keys are errors
// with a did-you-mean hint; values are type-, count- and range-checked; the scene is checked for sense
// (start and targets inside the room and clear of obstacles by the car's safe radius, obstacles inside
// the room). Every failure throws lightnav::Error "FILE: [section] key: what (expected ...)".
#include <string>
#include <vector>

#include "lightnav/world/scenario.h"
#include "lightnav/world/scenario_schema.h"

namespace lightnav::world {

// One "--set SECTION.KEY=VALUE" override.
struct ConfigOverride {
  std::string section, key, value;
};
// Parses "SECTION.KEY=VALUE" (the section may contain dots: the key is after the last one).
ConfigOverride parseOverride(const std::string& text);

// The sections world itself reads besides [obstacle.NAME] and [target.NAME].
const std::vector<std::string>& worldScenarioSections();

// Reads world's sections, then asks each of `schema`'s owners to validate its section; any other
// section is an error. With the empty schema only world's sections are allowed (modules that load a
// scenario for their own tests); the `lightnav` program's is studies::scenarioSchema().
Scenario loadScenario(const std::string& path, const std::vector<ConfigOverride>& overrides = {},
                      const ScenarioSchema& schema = {});
Scenario scenarioFromConfig(const Config& config, const ScenarioSchema& schema = {});

// Semantic checks (called by the loaders; public for generators of scenarios).
void validateScenario(const Scenario& s);

}  // namespace lightnav::world
