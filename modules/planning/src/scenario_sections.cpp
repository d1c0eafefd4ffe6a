#include "lightnav/planning/scenario_sections.h"

#include "lightnav/planning/planner_registry.h"
#include "lightnav/world/scenario.h"

namespace lightnav::planning {

std::vector<world::SectionOwner> scenarioSections() {
  // makePlanner reads [planner.NAME] strictly.
  std::vector<world::SectionOwner> out;
  for (const std::string& name : plannerNames())
    out.push_back({"planner." + name, "planning", [name](const world::Scenario& s) { makePlanner(name, s.config); }});
  return out;
}

}  // namespace lightnav::planning
