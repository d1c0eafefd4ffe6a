#pragma once
// Local planners by name ([run] local_planner), as planning's registry holds the global planners. A
// local planner turns the global reference into the controller the navigator drives, and says
// whether it needs what the depth camera sees (a LocalObstacleLayer the run then feeds).
// Adding a local planner: one source file with its factory (see teb_local_planner.cpp) and one line
// in local_planner_registry.cpp; a program may also add its own to a registry it holds.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/planning/planner.h"

namespace lightnav::nav {

class LocalObstacleLayer;

// What a local planner is given to build the controller of one drive.
struct LocalPlannerContext {
  const planning::PlanningProblem& problem;
  const planning::PlanResult& plan;         // the global reference
  planning::GlobalPlanner& global_planner;  // the planner that made it (for re-plans)
  LocalObstacleLayer* layer = nullptr;      // what the camera saw that the map lacks; null unless asked for
  std::function<double()> pose_sigma;       // current 1-sigma position uncertainty (m); empty: 0
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  // True: the run renders the camera and hands its depth frames to a LocalObstacleLayer.
  virtual bool usesObstacleLayer() const = 0;
  virtual std::unique_ptr<planning::Controller> makeController(const LocalPlannerContext& context) = 0;
};

// Builds a local planner with its options read (strictly) from `config`; throws lightnav::Error for
// bad options.
using LocalPlannerFactory = std::function<std::unique_ptr<LocalPlanner>(const Config& config)>;

class LocalPlannerRegistry {
 public:
  // The local planners lightnav ships: "none" (the global planner's own controller) and "teb".
  static const LocalPlannerRegistry& builtin();

  // Adds (or replaces) `name`.
  void add(const std::string& name, LocalPlannerFactory factory);
  std::vector<std::string> names() const;  // in the order they were added
  bool has(const std::string& name) const;
  // Throws lightnav::Error for an unknown name (with a "did you mean" hint) or bad options.
  std::unique_ptr<LocalPlanner> make(const std::string& name, const Config& config) const;
  // Throws Error "[run] local_planner: 'NAME' is not a valid choice ..." unless `name` is registered.
  void requireKnown(const Config& config, const std::string& name) const;
  // Reads every registered planner's sections, so a typo in one this run does not use is still caught.
  void validateSections(const Config& config) const;

 private:
  std::string unknownNameHint(const std::string& name) const;
  std::vector<std::pair<std::string, LocalPlannerFactory>> entries_;
};

}  // namespace lightnav::nav
