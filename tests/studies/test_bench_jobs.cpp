// The bench's jobs: their fixed order (scenario, start, target, planner, repeat), shards that split
// them without overlap (job by job, or room by room for the full pipeline), and the drawn starts:
// free where the car must stand, apart from the targets, the same for the same seed.
#include <gtest/gtest.h>

#include <set>

#include "lightnav/common/error.h"
#include "lightnav/planning/scenario_problem.h"
#include "lightnav/planning/srp.h"
#include "lightnav/studies/bench_runner.h"
#include "lightnav/world/room_generator.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

namespace {

std::vector<world::Scenario> rooms(int n) {
  std::vector<world::Scenario> out;
  for (int i = 0; i < n; ++i) out.push_back(world::generateRandomRoom({}, 5, i));
  return out;
}

bool same(const Pose2& a, const Pose2& b) { return a.x == b.x && a.y == b.y && a.theta == b.theta; }

}  // namespace

TEST(BenchJobs, DrawnStartsComeAfterTheScenariosOwnInTheFixedOrder) {
  const auto scenarios = rooms(2);
  const auto jobs = studies::benchJobs(scenarios, {"cbf", "apf"}, {"all"}, 1, 2);
  ASSERT_EQ(jobs.size(), 2u * 3 * scenarios[0].targets.size() * 2);
  for (std::size_t i = 0; i < jobs.size(); ++i) EXPECT_EQ(jobs[i].index, i);
  EXPECT_EQ(jobs[0].start, 0);
  EXPECT_EQ(jobs[1].planner, "apf");
  EXPECT_EQ(jobs[2].start, 1);
  EXPECT_EQ(jobs[4].start, 2);
  EXPECT_EQ(jobs[6].scenario, 1u);
  // Each job carries its start's pose: the scenario's own, or the one drawn for (scenario, k).
  EXPECT_TRUE(same(jobs[0].start_pose, scenarios[0].car.start));
  EXPECT_TRUE(same(jobs[2].start_pose, studies::drawnStart(scenarios[0], 1)));
  EXPECT_TRUE(same(jobs[3].start_pose, jobs[2].start_pose));
  EXPECT_TRUE(same(jobs[6].start_pose, scenarios[1].car.start));
}

TEST(BenchJobs, ShardsSplitJobByJobOrRoomByRoomWithoutOverlap) {
  const auto scenarios = rooms(5);
  const auto jobs = studies::benchJobs(scenarios, {"cbf"}, {"all"}, 1, 1);
  for (const bool byScenario : {false, true}) {
    std::set<std::size_t> seen;
    for (int i = 0; i < 3; ++i) {
      std::set<std::size_t> roomsOfShard;
      for (const auto& j : jobs)
        if (studies::Shard{i, 3}.owns(j, byScenario)) {
          EXPECT_TRUE(seen.insert(j.index).second);
          roomsOfShard.insert(j.scenario);
        }
      if (byScenario) {  // each room's jobs in one shard: rooms i, i + 3, ...
        for (std::size_t r : roomsOfShard) EXPECT_EQ(int(r % 3), i);
      }
    }
    EXPECT_EQ(seen.size(), jobs.size());
  }
}

TEST(BenchJobs, DrawnStartsStandClearAwayFromTheTargetsAndRepeat) {
  const world::Scenario s = world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini");
  const planning::PlanningProblem p = planning::problemFromScenario(s, s.targets.front());
  const std::vector<Circle> srp = planning::srpCircles(p.obstacles, p.vehicle.safe_radius);
  EXPECT_TRUE(same(studies::drawnStart(s, 0), s.car.start));
  std::set<std::pair<double, double>> distinct;
  for (int k = 1; k <= 50; ++k) {
    const Pose2 q = studies::drawnStart(s, k);
    EXPECT_TRUE(planning::standsClear(q.position(), p, srp, 0.3)) << k;
    for (const auto& t : s.targets) EXPECT_GE((t.position - q.position()).norm(), 0.5) << k;
    EXPECT_TRUE(same(studies::drawnStart(s, k), q));  // from the seed and k only
    distinct.insert({q.x, q.y});
  }
  EXPECT_EQ(distinct.size(), 50u);
  world::Scenario other = s;
  other.seed = s.seed + 1;
  EXPECT_FALSE(same(studies::drawnStart(other, 1), studies::drawnStart(s, 1)));
  // A room with no free floor: one clear error, not an endless draw.
  world::Scenario full = s;
  full.car.safe_radius = 6;
  EXPECT_THROW(studies::drawnStart(full, 1), Error);
}
