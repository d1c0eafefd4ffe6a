#pragma once
// Creates planners by name, each configured from its INI section [planner.<name>].
#include <memory>
#include <string>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/planning/planner.h"

namespace lightnav::planning {

// The registered planner names ("cbf", ...), in registration order.
std::vector<std::string> plannerNames();

// Builds planner `name` with options from section [planner.<name>] of `config` (strictly validated:
// unknown keys are errors). Throws lightnav::Error for an unknown name.
std::unique_ptr<GlobalPlanner> makePlanner(const std::string& name, const Config& config);

// Validates the [planner.*] sections of `config` for every registered planner, so a typo in a
// section not used by this run is still caught before anything runs.
void validatePlannerSections(const Config& config);

}  // namespace lightnav::planning
