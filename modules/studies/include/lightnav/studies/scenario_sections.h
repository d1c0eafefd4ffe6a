#pragma once
// The scenario sections lightnav::studies owns, each with the reader that validates it
// (world/scenario_schema.h; the loader asks them).
#include <vector>

#include "lightnav/world/scenario_schema.h"

namespace lightnav::studies {

// [mapping]: the mapping drive's route and the mapping algorithms (MappingRouteOptions, MappingOptions).
std::vector<world::SectionOwner> scenarioSections();

}  // namespace lightnav::studies

#include <string>

#include "lightnav/world/scenario_loader.h"

namespace lightnav::studies {

// Every module's sections, in the order the `lightnav` program validates them, with the planner and
// local-planner names [run] accepts: the whole scenario format.
world::ScenarioSchema scenarioSchema();

// world::loadScenario with scenarioSchema(): a scenario as `lightnav` reads it.
world::Scenario loadScenario(const std::string& path, const std::vector<world::ConfigOverride>& overrides = {});

}  // namespace lightnav::studies
