#pragma once
// The scenario sections lightnav::render owns, each with the reader that validates it
// (world/scenario_schema.h; the loader asks them).
#include <vector>

#include "lightnav/world/scenario_schema.h"

namespace lightnav::render {

// [render]: the synthetic camera's noise and shading (RenderOptions).
std::vector<world::SectionOwner> scenarioSections();

}  // namespace lightnav::render
