#pragma once
// The scenario sections lightnav::nav owns, each with the reader that validates it
// (world/scenario_schema.h; the loader asks them).
#include <vector>

#include "lightnav/world/scenario_schema.h"

namespace lightnav::nav {

// [teb_controller] and [local_layer] of the TEB local planner, every registered local planner's
// sections, and [vslam]: the tracker the visual localizer runs (vslam::TrackerOptions).
std::vector<world::SectionOwner> scenarioSections();

}  // namespace lightnav::nav
