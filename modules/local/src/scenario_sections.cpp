#include "lightnav/local/scenario_sections.h"

#include "lightnav/local/teb_options.h"
#include "lightnav/world/scenario.h"

namespace lightnav::local {

std::vector<world::SectionOwner> scenarioSections() {
  return {{"teb", "local", [](const world::Scenario& s) { TebOptions::load(s.config); }}};
}

}  // namespace lightnav::local
