#pragma once
// The scenario sections lightnav::local owns, each with the reader that validates it
// (world/scenario_schema.h; the loader asks them).
#include <vector>

#include "lightnav/world/scenario_schema.h"

namespace lightnav::local {

// [teb]: the Timed-Elastic-Band band and its solver (TebOptions).
std::vector<world::SectionOwner> scenarioSections();

}  // namespace lightnav::local
