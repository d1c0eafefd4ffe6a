// `local_planner = teb`: the Timed-Elastic-Band controller (teb_controller.h) over the global
// reference, with the local obstacle layer for what the map does not hold.
#include "lightnav/nav/local_planner.h"
#include "lightnav/nav/teb_controller.h"

namespace lightnav::nav {
namespace {

class TebLocalPlanner : public LocalPlanner {
 public:
  explicit TebLocalPlanner(const TebControllerOptions& options) : options_(options) {}
  bool usesObstacleLayer() const override { return true; }
  std::unique_ptr<planning::Controller> makeController(const LocalPlannerContext& c) override {
    return std::make_unique<TebController>(c.problem, c.plan, options_, c.layer, &c.global_planner, c.pose_sigma);
  }

 private:
  TebControllerOptions options_;
};

}  // namespace

std::unique_ptr<LocalPlanner> makeTebLocalPlanner(const Config& config) {
  return std::make_unique<TebLocalPlanner>(TebControllerOptions::load(config));  // [teb], [teb_controller]
}

}  // namespace lightnav::nav
