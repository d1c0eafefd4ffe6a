#include "lightnav/planning/planner_registry.h"

#include "lightnav/common/error.h"
#include "lightnav/common/text.h"

namespace lightnav::planning {

// Each planner's factory lives in its own source file.
std::unique_ptr<GlobalPlanner> makeCbfPlanner(const Config& config);
std::unique_ptr<GlobalPlanner> makeApfPlanner(const Config& config);
std::unique_ptr<GlobalPlanner> makeVoronoiPlanner(const Config& config);

namespace {
struct Registration {
  const char* name;
  std::unique_ptr<GlobalPlanner> (*make)(const Config&);
};
// One line per planner.
const Registration kPlanners[] = {
    {"cbf", &makeCbfPlanner},
    {"apf", &makeApfPlanner},
    {"voronoi", &makeVoronoiPlanner},
};
}  // namespace

std::vector<std::string> plannerNames() {
  std::vector<std::string> names;
  for (const auto& r : kPlanners) names.emplace_back(r.name);
  return names;
}

std::unique_ptr<GlobalPlanner> makePlanner(const std::string& name, const Config& config) {
  for (const auto& r : kPlanners)
    if (name == r.name) return r.make(config);
  std::string list;
  for (const auto& n : plannerNames()) list += (list.empty() ? "" : " | ") + n;
  throw Error("planner '" + name + "' is not available" + didYouMeanHint(name, plannerNames()) + " (expected " + list + ")");
}

void validatePlannerSections(const Config& config) {
  for (const auto& r : kPlanners) r.make(config);
}

}  // namespace lightnav::planning
