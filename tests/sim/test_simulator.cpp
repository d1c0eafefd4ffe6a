// The Box2D simulator: unicycle kinematics (the paper's eq. 1), contacts and exact clearance.
#include <gtest/gtest.h>

#include <limits>

#include "lightnav/common/config.h"
#include "lightnav/sim/simulator.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {

world::Scenario scenarioFrom(const std::string& extra, const std::string& start = "0 0 0") {
  const std::string text = "[room]\nsize = 10 10\n[car]\nstart = " + start + "\n[target.a]\npose = 4 4\n" + extra;
  return world::scenarioFromConfig(Config::fromText(text, "test.ini"));
}

void drive(sim::Simulator& s, double v, double w, double seconds, double dt = 0.01) {
  s.setCommand(v, w);
  const int n = int(std::lround(seconds / dt));
  for (int i = 0; i < n; ++i) s.step(dt);
}

}  // namespace

TEST(Simulator, StraightLineAlongHeading) {
  sim::Simulator s(scenarioFrom("", "-2 -1 30"));
  drive(s, 0.5, 0.0, 4.0);
  const Pose2 p = s.carPose();
  EXPECT_NEAR(p.x, -2 + 2.0 * std::cos(deg2rad(30)), 2e-3);
  EXPECT_NEAR(p.y, -1 + 2.0 * std::sin(deg2rad(30)), 2e-3);
  EXPECT_NEAR(p.theta, deg2rad(30), 1e-4);
  EXPECT_NEAR(s.carSpeed(), 0.5, 1e-4);
  EXPECT_EQ(s.collisionCount(), 0);
  EXPECT_NEAR(s.time(), 4.0, 1e-9);
}

TEST(Simulator, TurnInPlaceAndCircleRadius) {
  sim::Simulator s(scenarioFrom(""));
  drive(s, 0.0, 1.0, kPi / 2);
  EXPECT_NEAR(s.carPose().theta, kPi / 2, 2e-3);
  EXPECT_NEAR(s.carPose().position().norm(), 0.0, 1e-4);
  // v / omega = 0.6 m: after a half turn the car is one diameter away.
  sim::Simulator c(scenarioFrom(""));
  drive(c, 0.3, 0.5, kPi / 0.5, 0.005);
  EXPECT_NEAR(c.carPose().position().norm(), 1.2, 5e-3);
}

TEST(Simulator, WallContactIsACollisionAndStopsTheCar) {
  sim::Simulator s(scenarioFrom("", "4 0 0"));  // 1 m from the east wall, heading east
  double clearanceAtFirstContact = -1;
  s.setCommand(0.5, 0.0);
  for (int i = 0; i < 400; ++i) {
    s.step(0.01);
    if (s.collisionCount() > 0 && clearanceAtFirstContact < 0) clearanceAtFirstContact = s.clearance();
  }
  EXPECT_GE(s.collisionCount(), 1);
  EXPECT_GE(clearanceAtFirstContact, 0.0);
  EXPECT_LE(clearanceAtFirstContact, 0.01);  // contact begins when the true shapes touch
  EXPECT_LE(s.carPose().x + 0.15, 5.0 + 0.01);  // the wall holds
}

TEST(Simulator, TableBlocksOverItsWholeFootprint) {
  sim::Simulator s(scenarioFrom("[obstacle.t]\nshape = table\ncenter = 2 0\nsize = 1 1 0.75\n"));
  EXPECT_NEAR(s.clearance(), 2 - 0.5 - 0.15, 1e-6);  // exact: front of car to near edge of the table
  drive(s, 0.5, 0.0, 6.0);
  EXPECT_GE(s.collisionCount(), 1);
  EXPECT_LT(s.carPose().x, 1.5);  // never under the table
}

TEST(Simulator, ClearanceIsExactForRotatedShapes) {
  const auto sc = scenarioFrom("[obstacle.c]\nshape = cylinder\ncenter = 0 2\nsize = 0.6 0.6 1\n", "0 0 90");
  sim::Simulator s(sc);
  EXPECT_NEAR(s.clearance(), 2 - 0.3 - 0.15, 1e-6);
  EXPECT_NEAR(sim::carClearance(sc, {0, 0, 0}, 0), 2 - 0.3 - 0.10, 1e-9);  // sideways: half the width
}

TEST(Simulator, MovingObstacleFollowsItsPath) {
  const auto sc = scenarioFrom("[obstacle.m]\nshape = box\nsize = 0.4 0.4 0.5\npath = -3 3 3 3\nspeed = 0.5\n");
  sim::Simulator s(sc);
  drive(s, 0.0, 0.0, 4.0);
  const auto fp = s.obstacleFootprints();
  ASSERT_EQ(fp.size(), 1u);
  EXPECT_NEAR(fp[0].center.x, -1.0, 1e-9);
  EXPECT_NEAR(sc.obstacles[0].centerAt(14.0).x, 2.0, 1e-9);  // 7 m: back from the end after 6 m
}

// The [faults] kidnap: the car is put elsewhere (no contact on the way: it does not travel) and
// goes on from there with the command it had.
TEST(Simulator, TeleportedCarGoesOnFromItsNewPose) {
  sim::Simulator s(scenarioFrom("[obstacle.b]\nshape = box\ncenter = 2 0\nsize = 1 1 0.5\n", "0 0 0"));
  drive(s, 0.5, 0.0, 1.0);
  // Across the box to its far side, facing +y.
  s.setCarPose({3.5, 0.0, kPi / 2});
  EXPECT_NEAR(s.carPose().x, 3.5, 1e-6);
  EXPECT_NEAR(s.carPose().theta, kPi / 2, 1e-6);
  drive(s, 0.5, 0.0, 1.0);
  const Pose2 p = s.carPose();
  EXPECT_NEAR(p.x, 3.5, 2e-3);
  EXPECT_NEAR(p.y, 0.5, 2e-3);
  EXPECT_EQ(s.collisionCount(), 0);
  EXPECT_NEAR(s.clearance(), sim::carClearance(scenarioFrom("[obstacle.b]\nshape = box\ncenter = 2 0\nsize = 1 1 0.5\n"), p, s.time()), 1e-9);
}

TEST(Simulator, CarDrivenIntoAWallCollidesWhileMoving) {
  sim::Simulator s(scenarioFrom("", "4 0 0"));  // 1 m from the east wall, heading east
  drive(s, 0.3, 0.0, 5.0);                      // reaches it after 2.8 s, then keeps pushing
  EXPECT_EQ(s.collisionCount(), 1);
  EXPECT_EQ(s.collisionsWhileMovingCount(), 1);
  EXPECT_TRUE(s.inContact());
}

TEST(Simulator, BoxMovingIntoAStandingCarIsNotACollisionWhileMoving) {
  // The box's near edge starts 1.65 m ahead of the car's front and closes at 0.5 m/s.
  sim::Simulator s(scenarioFrom("[obstacle.m]\nshape = box\nsize = 0.4 0.4 0.5\npath = 2 0 -4 0\nspeed = 0.5\n"));
  drive(s, 0.0, 0.0, 3.0);
  EXPECT_EQ(s.collisionCount(), 0);
  EXPECT_NEAR(s.timeToCollision(), (1.65 - 0.5 * 3.0) / 0.5, 2e-3);  // the car stands, the box comes
  drive(s, 0.0, 0.0, 0.32);  // the box has just reached the car (at 3.3 s)
  EXPECT_EQ(s.collisionCount(), 1);
  EXPECT_EQ(s.collisionsWhileMovingCount(), 0);
  EXPECT_TRUE(s.inContact());
  // Pushed along, the car only moves with the box: Box2D may end the contact for a step and begin it
  // again, one more collision, still not one the car drove into.
  drive(s, 0.0, 0.0, 1.5);
  EXPECT_GE(s.collisionCount(), 1);
  EXPECT_EQ(s.collisionsWhileMovingCount(), 0);
  EXPECT_LT(s.carPose().x, -0.5);
}

TEST(Simulator, TimeToCollisionOfACarDrivingAtAWall) {
  const double d = 1.0, v = 0.3, dt = 0.01;  // car midpoint d from the east wall
  sim::Simulator s(scenarioFrom("", "4 0 0"));
  EXPECT_EQ(s.timeToCollision(), std::numeric_limits<double>::infinity());  // standing
  drive(s, v, 0.0, dt, dt);  // one step: the car has its speed and has moved v dt
  EXPECT_NEAR(s.timeToCollision(), (d - 0.15) / v - dt, 1e-3);
  // Beyond the horizon nothing is hit; closer, the time shrinks with the distance left.
  EXPECT_EQ(s.timeToCollision(1.0), std::numeric_limits<double>::infinity());
  drive(s, v, 0.0, 2.0, dt);
  EXPECT_NEAR(s.timeToCollision(), (d - 0.15) / v - 2.0 - dt, 1e-3);
  drive(s, v, 0.0, 1.5, dt);  // against the wall
  EXPECT_EQ(s.timeToCollision(), 0.0);
}

TEST(Simulator, TimeToCollisionWithObstacles) {
  const auto table = scenarioFrom("[obstacle.t]\nshape = table\ncenter = 2 0\nsize = 1 1 0.75\n");
  EXPECT_NEAR(sim::carTimeToCollision(table, {0, 0, 0}, {0.5, 0}, 0, 5), (2 - 0.5 - 0.15) / 0.5, 3e-3);
  EXPECT_EQ(sim::carTimeToCollision(table, {0, 0, 0}, {-0.5, 0}, 0, 1), std::numeric_limits<double>::infinity());
  // Moving sideways past the table's corner with 0.05 m to spare: no hit; into it: a hit.
  EXPECT_EQ(sim::carTimeToCollision(table, {1.3, -2, 0}, {0, 0.5}, 0, 5), std::numeric_limits<double>::infinity());
  EXPECT_NEAR(sim::carTimeToCollision(table, {1.4, -2, 0}, {0, 0.5}, 0, 5), (2 - 0.5 - 0.1) / 0.5, 3e-3);
  const auto disc = scenarioFrom("[obstacle.c]\nshape = cylinder\ncenter = 0 2\nsize = 0.6 0.6 1\n");
  EXPECT_NEAR(sim::carTimeToCollision(disc, {0, 0, kPi / 2}, {0, 0.4}, 0, 5), (2 - 0.3 - 0.15) / 0.4, 3e-3);
  // A box moving toward a standing car, along its path at its speed.
  const auto mover = scenarioFrom("[obstacle.m]\nshape = box\nsize = 0.4 0.4 0.5\npath = 2 0 -4 0\nspeed = 0.5\n");
  EXPECT_NEAR(sim::carTimeToCollision(mover, {0, 0, 0}, {0, 0}, 0, 5), (2 - 0.2 - 0.15) / 0.5, 3e-3);
  EXPECT_NEAR(sim::carTimeToCollision(mover, {0, 0, 0}, {0.3, 0}, 0, 5), (2 - 0.2 - 0.15) / 0.8, 3e-3);
}
