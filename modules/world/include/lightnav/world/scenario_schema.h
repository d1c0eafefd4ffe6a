#pragma once
// What the modules above `world` add to the scenario format. `world` owns [scenario], [room], [car],
// [camera], [run], [faults], [obstacle.NAME] and [target.NAME]; every other section belongs to the
// module whose options read it ([vslam] to the tracker, [teb] to the local planner, ...). Each module
// declares its sections with the reader that validates them, and the loader asks them, so `world`
// never names a section of a module above it. The full schema of the `lightnav` program is
// studies::scenarioSchema().
#include <functional>
#include <string>
#include <vector>

namespace lightnav::world {

struct Scenario;

// One section (or a family of sections) and the module reader that checks it.
struct SectionOwner {
  std::string section;  // "vslam"; a family ends in '.': "planner." ([planner.cbf], [planner.apf], ...)
  std::string module;   // the module that reads it ("vslam"), for docs and messages
  // Reads the section strictly from scenario.config (unknown keys, bad values: lightnav::Error).
  std::function<void(const Scenario& scenario)> validate;
};

struct ScenarioSchema {
  std::vector<SectionOwner> sections;       // validated in this order, after world's own
  std::vector<std::string> planners;        // the values [run] planner accepts; empty: any name
  std::vector<std::string> local_planners;  // the values [run] local_planner accepts; empty: any name
};

}  // namespace lightnav::world
