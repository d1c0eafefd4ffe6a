#include "lightnav/studies/scenario_sections.h"

#include "lightnav/local/scenario_sections.h"
#include "lightnav/mapping/mapping_options.h"
#include "lightnav/nav/local_planner.h"
#include "lightnav/nav/scenario_sections.h"
#include "lightnav/planning/planner_registry.h"
#include "lightnav/planning/scenario_sections.h"
#include "lightnav/render/scenario_sections.h"
#include "lightnav/studies/exploration.h"
#include "lightnav/studies/mapping_route.h"

namespace lightnav::studies {

std::vector<world::SectionOwner> scenarioSections() {
  return {{"mapping", "studies", [](const world::Scenario& s) {
             // One section, two readers: the drive's route keys, then every mapping algorithm's (which
             // rejects the keys neither read).
             ConfigSection section = s.config.section("mapping");
             MappingRouteOptions::readFrom(section, s);
             ExplorationOptions::readFrom(section);
             mapping::MappingOptions::loadFrom(section);
           }}};
}

world::ScenarioSchema scenarioSchema() {
  world::ScenarioSchema schema;
  for (auto part : {planning::scenarioSections(), render::scenarioSections(), nav::scenarioSections(),
                    studies::scenarioSections(), local::scenarioSections()})
    schema.sections.insert(schema.sections.end(), part.begin(), part.end());
  schema.planners = planning::plannerNames();
  schema.local_planners = nav::LocalPlannerRegistry::builtin().names();
  return schema;
}

world::Scenario loadScenario(const std::string& path, const std::vector<world::ConfigOverride>& overrides) {
  return world::loadScenario(path, overrides, scenarioSchema());
}

}  // namespace lightnav::studies
