// The simulated rig's ground truth of a drive: the smallest time to collision over every physics
// step, and the contacts the car drove into.
#include <gtest/gtest.h>

#include <string>

#include "lightnav/common/config.h"
#include "lightnav/rig/simulated_rig.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {
world::Scenario roomWithCarAt(const std::string& start) {
  return world::scenarioFromConfig(
      Config::fromText("[room]\nsize = 10 10\n[car]\nstart = " + start + "\n[target.a]\npose = 4 4\n", "test.ini"));
}
}  // namespace

TEST(SimulatedRig, MinTimeToCollisionOfADriveStraightAtAWall) {
  const double d = 1.0, v = 0.3, halfLength = 0.15;  // midpoint 1 m from the east wall, heading east
  rig::SimulatedRig rig(roomWithCarAt("4 0 0"), false, false);
  EXPECT_EQ(rig.minTimeToCollision(), std::numeric_limits<double>::infinity());  // standing at the start
  rig.car().sendVelocityCommand(v, 0.0);
  rig.car().waitForNextCycle(0.05);
  // The smallest so far is the last step's: (d - half length) / v less the time driven.
  EXPECT_NEAR(rig.minTimeToCollision(), (d - halfLength) / v - 0.05, 2e-3);
  for (int i = 0; i < 19; ++i) rig.car().waitForNextCycle(0.05);
  EXPECT_NEAR(rig.minTimeToCollision(), (d - halfLength) / v - 1.0, 2e-3);
  EXPECT_EQ(rig.simulator().collisionCount(), 0);
  for (int i = 0; i < 60; ++i) rig.car().waitForNextCycle(0.05);  // into the wall, and pushing on
  EXPECT_EQ(rig.minTimeToCollision(), 0.0);
  EXPECT_EQ(rig.simulator().collisionCount(), 1);
  EXPECT_EQ(rig.simulator().collisionsWhileMovingCount(), 1);
}
