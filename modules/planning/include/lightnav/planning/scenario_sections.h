#pragma once
// The scenario sections lightnav::planning owns, each with the reader that validates it
// (world/scenario_schema.h; the loader asks them).
#include <vector>

#include "lightnav/world/scenario_schema.h"

namespace lightnav::planning {

// [planner.NAME] of every registered global planner (its options struct).
std::vector<world::SectionOwner> scenarioSections();

}  // namespace lightnav::planning
