#include "lightnav/render/scenario_sections.h"

#include "lightnav/render/render_options.h"
#include "lightnav/world/scenario.h"

namespace lightnav::render {

std::vector<world::SectionOwner> scenarioSections() {
  return {{"render", "render", [](const world::Scenario& s) { RenderOptions::fromConfig(s.config); }}};
}

}  // namespace lightnav::render
