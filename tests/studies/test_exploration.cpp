// The explorer's choices on grids made by hand: it looks at the unknown from a reachable pose,
// facing it, from the distance the camera proves floor free at; it never picks a frontier it cannot
// see (behind a fence: exploring ends); frontier looked at and left unresolved is set aside; with no
// frontier left it visits the places it has not driven near.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lightnav/common/error.h"
#include "lightnav/studies/exploration.h"
#include "error_message.h"

using namespace lightnav;

namespace {

constexpr float kFree = 0.05f, kOccupied = 0.95f;
const mapping::MapExtent kRoom{-3, 3, -3, 3};

mapping::OccupancyGrid roomGrid() {
  mapping::OccupancyGrid g = mapping::OccupancyGrid::covering({-3.2, 3.2, -3.2, 3.2}, 0.05, 0.5f);
  return g;
}

void fill(mapping::OccupancyGrid& g, double x0, double x1, double y0, double y1, float p) {
  for (int cy = 0; cy < g.height; ++cy)
    for (int cx = 0; cx < g.width; ++cx) {
      const Vec2 c = g.cellCenter(cx, cy);
      if (c.x >= x0 && c.x < x1 && c.y >= y0 && c.y < y1) g.occupancy[g.index(cx, cy)] = p;
    }
}

const Pose2 kCar{-2, 0, 0};

TEST(Explorer, LooksAtTheUnknownFromAReachablePoseFacingIt) {
  mapping::OccupancyGrid g = roomGrid();
  fill(g, -3, 0.5, -3, 3, kFree);  // the west part known free, the east part never seen
  const studies::ExplorationOptions o;
  studies::Explorer explorer(o, kRoom, kCar, 0.25);
  const auto goal = explorer.nextGoal(g, kCar);
  ASSERT_TRUE(goal.has_value());
  EXPECT_GE(goal->gain, o.min_gain);
  // Facing east, from where the frontier (x = 0.5) lies between view_min and view_max ahead.
  EXPECT_LT(std::abs(wrapToPi(goal->pose.theta)), deg2rad(30));
  EXPECT_GE(0.5 - goal->pose.x, o.view_min - 0.3);
  EXPECT_LE(0.5 - goal->pose.x, o.view_max + 0.1);
  // The path runs from the car to the goal.
  ASSERT_GE(goal->path.size(), 2u);
  EXPECT_LT((goal->path.front() - kCar.position()).norm(), 0.05);
  EXPECT_LT((goal->path.back() - goal->pose.position()).norm(), 1e-9);
  EXPECT_GT(explorer.frontierLength(g), 5.0);
}

TEST(Explorer, AFrontierBehindAFenceIsNoGoalAndExploringEnds) {
  mapping::OccupancyGrid g = roomGrid();
  fill(g, -3, 3, -3, 3, kFree);
  // The north-east corner fenced off (occupied), a pocket inside it partly unknown: its frontier
  // cannot be reached, and the fence hides it from every reachable pose.
  fill(g, 1.0, 3.0, 1.0, 1.1, kOccupied);
  fill(g, 1.0, 1.1, 1.0, 3.0, kOccupied);
  fill(g, 2.0, 3.0, 2.0, 3.0, 0.5f);
  studies::Explorer explorer(studies::ExplorationOptions{}, kRoom, kCar, 0.25);
  EXPECT_GT(explorer.frontierLength(g), 1.0);
  EXPECT_FALSE(explorer.nextGoal(g, kCar).has_value());
}

TEST(Explorer, FrontierLookedAtAndLeftUnresolvedIsSetAside) {
  mapping::OccupancyGrid g = roomGrid();
  fill(g, -3, 0.5, -3, 3, kFree);
  studies::Explorer explorer(studies::ExplorationOptions{}, kRoom, kCar, 0.25);
  const auto first = explorer.nextGoal(g, kCar);
  ASSERT_TRUE(first.has_value());
  const double before = explorer.frontierLength(g);
  explorer.setAside(g, *first);
  EXPECT_LT(explorer.frontierLength(g), before);
  const auto second = explorer.nextGoal(g, kCar);
  if (second) {
    for (std::size_t b : second->seen) EXPECT_EQ(std::count(first->seen.begin(), first->seen.end(), b), 0);
  }
}

TEST(Explorer, TheCarsFootprintIsFreeFloorWhateverTheCameraSaw) {
  // Nothing seen yet but a patch ahead: the car stands on unknown cells and can still leave them.
  mapping::OccupancyGrid g = roomGrid();
  fill(g, -1.7, 0.0, -0.6, 0.6, kFree);
  studies::Explorer explorer(studies::ExplorationOptions{}, kRoom, kCar, 0.25);
  explorer.markDriven({-1.8, 0});
  const auto home = explorer.cheapestOf(g, {-1.2, 0, 0}, {kCar}, 0.3);
  ASSERT_TRUE(home.has_value());
  EXPECT_LT((home->pose.position() - kCar.position()).norm(), 0.3);
}

TEST(Explorer, VisitsTheReachablePlacesFarFromWhereItDroveUntilNoneIsLeft) {
  // All of the room known free, the car driven along y = 0 only: the places more than
  // visit_distance off that line call for visits; the east half fenced off does not.
  mapping::OccupancyGrid g = roomGrid();
  fill(g, -3, 3, -3, 3, kFree);
  fill(g, 0.4, 0.5, -3, 3, kOccupied);
  studies::ExplorationOptions o;
  o.visit_distance = 1.5;
  studies::Explorer explorer(o, kRoom, kCar, 0.25);
  for (double x = -2.5; x <= 0; x += 0.1) explorer.markDriven({x, 0});
  const Pose2 car{0, 0, 0};
  auto visit = explorer.nextVisit(g, car);
  ASSERT_TRUE(visit.has_value());
  EXPECT_GT(std::abs(visit->pose.y), 1.5);        // into the places far from the track
  EXPECT_LT(visit->pose.x, 0.4 - o.clearance);    // on the car's side of the fence
  ASSERT_GE(visit->path.size(), 2u);
  EXPECT_LT((visit->path.back() - visit->pose.position()).norm(), 1e-9);
  // Driven there and to the other side: nothing far from the track is left (but what is set aside).
  std::size_t visits = 0;
  Pose2 at = car;
  while (visit && visits < 20) {
    ++visits;
    if (visits == 1) {
      explorer.setAsideVisit(*visit);  // the first given up: the places near it are no visits
    } else {
      for (const Vec2& p : visit->path) explorer.markDriven(p);
      at = visit->pose;
    }
    const auto next = explorer.nextVisit(g, at);
    if (next && visits == 1) {
      EXPECT_GT((next->pose.position() - visit->pose.position()).norm(), o.visit_distance);
    }
    visit = next;
  }
  EXPECT_FALSE(visit.has_value());
  EXPECT_LE(visits, 6u);
  // visit_distance 0: never a visit.
  o.visit_distance = 0;
  EXPECT_FALSE(studies::Explorer(o, kRoom, kCar, 0.25).nextVisit(g, car).has_value());
}

TEST(ExplorationOptions, BadKeysNameThemselves) {
  // The message of reading [mapping] from `text`; "" when it is accepted.
  const auto readError = [](const char* text) {
    const Config c = Config::fromText(text, "room.ini");
    ConfigSection sec = c.section("mapping");
    return test::errorMessageOf([&] { studies::ExplorationOptions::readFrom(sec); });
  };
  const std::string views = readError("[mapping]\nexplore_view_min = 3\nexplore_view_max = 2\n");
  EXPECT_NE(views.find("explore_view_max"), std::string::npos) << "accepted view_max < view_min: " << views;
  EXPECT_NE(views.find("room.ini"), std::string::npos) << views;
  const std::string rate = readError("[mapping]\nexplore_look_around_rate = 0\n");
  EXPECT_NE(rate.find("explore_look_around_rate"), std::string::npos) << "accepted a look-around rate of 0: " << rate;
  const Config fine = Config::fromText("[mapping]\nexplore_look_around_rate = 0.8\n", "room.ini");
  ConfigSection fineSec = fine.section("mapping");
  EXPECT_DOUBLE_EQ(studies::ExplorationOptions::readFrom(fineSec).look_around_rate, 0.8);
}

}  // namespace
