// A local planner added to a registry by name drives a scenario run, as the built-in ones do.
#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "lightnav/common/error.h"
#include "lightnav/nav/local_planner.h"
#include "lightnav/rig/scenario_run.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {

world::Scenario paperRoom(const std::string& localPlanner) {
  return world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini",
                             {{"run", "local_planner", localPlanner}, {"run", "max_time", "30"}});
}

// Drives with the global planner's controller and counts the cycles it was asked for a command.
class CountingLocalPlanner : public nav::LocalPlanner {
 public:
  explicit CountingLocalPlanner(int* cycles) : cycles_(cycles) {}
  bool usesObstacleLayer() const override { return false; }
  std::unique_ptr<planning::Controller> makeController(const nav::LocalPlannerContext& c) override {
    struct Counting : planning::Controller {
      std::unique_ptr<planning::Controller> inner;
      int* cycles;
      planning::ControlOutput compute(const planning::ControlInput& in) override {
        ++*cycles;
        return inner->compute(in);
      }
    };
    auto ctl = std::make_unique<Counting>();
    ctl->inner = c.global_planner.makeController(c.problem, c.plan);
    ctl->cycles = cycles_;
    return ctl;
  }

 private:
  int* cycles_;
};

// Never moves the car.
class StandStillLocalPlanner : public nav::LocalPlanner {
 public:
  bool usesObstacleLayer() const override { return false; }
  std::unique_ptr<planning::Controller> makeController(const nav::LocalPlannerContext&) override {
    struct Still : planning::Controller {
      planning::ControlOutput compute(const planning::ControlInput&) override { return {}; }
    };
    return std::make_unique<Still>();
  }
};

}  // namespace

TEST(LocalPlannerRegistry, TheBuiltinOnesAreTebAndNone) {
  const auto names = nav::LocalPlannerRegistry::builtin().names();
  EXPECT_EQ(names, (std::vector<std::string>{"teb", "none"}));
}

TEST(LocalPlannerRegistry, AnAddedPlannerDrivesTheRunLikeTheControllerItWraps) {
  int cycles = 0;
  nav::LocalPlannerRegistry registry = nav::LocalPlannerRegistry::builtin();
  registry.add("counting", [&cycles](const Config&) { return std::make_unique<CountingLocalPlanner>(&cycles); });
  rig::RunOptions options;
  options.local_planners = &registry;
  const rig::RunResult counted = rig::runScenario(paperRoom("counting"), "t1", options);
  const rig::RunResult plain = rig::runScenario(paperRoom("none"), "t1", options);
  EXPECT_EQ(counted.local_planner, "counting");
  EXPECT_TRUE(counted.goal_reached);
  ASSERT_EQ(counted.trajectory.size(), plain.trajectory.size());
  EXPECT_EQ(counted.trajectory.back().pose.x, plain.trajectory.back().pose.x);
  EXPECT_EQ(counted.trajectory.back().pose.y, plain.trajectory.back().pose.y);
  // One command per control cycle of the drive (the last sample is the stop at the goal).
  EXPECT_GE(cycles, int(counted.trajectory.size()) - 1);
}

TEST(LocalPlannerRegistry, APlannerThatNeverMovesEndsTheRunWithoutProgress) {
  nav::LocalPlannerRegistry registry;
  registry.add("still", [](const Config&) { return std::make_unique<StandStillLocalPlanner>(); });
  rig::RunOptions options;
  options.local_planners = &registry;
  const rig::RunResult r = rig::runScenario(paperRoom("still"), "t1", options);
  EXPECT_FALSE(r.goal_reached);
  EXPECT_EQ(r.reason, "deadlock");
  EXPECT_EQ(r.path_length_m, 0.0);
  // Standing in a still room: nothing is ever on a collision course.
  EXPECT_EQ(r.collisions, 0);
  EXPECT_EQ(r.min_time_to_collision_s, std::numeric_limits<double>::infinity());
}

TEST(LocalPlannerRegistry, AnUnknownNameIsBadInputNamingTheKey) {
  try {
    rig::runScenario(paperRoom("tebb"), "t1");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("[run] local_planner"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'teb'"), std::string::npos) << m;
  }
}
