#include "lightnav/rig/map_faults.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "lightnav/common/error.h"
#include "lightnav/common/random.h"
#include "lightnav/common/text.h"
#include "lightnav/planning/srp.h"

namespace lightnav::rig {
namespace {

constexpr std::uint64_t kMapStream = 0x6d61'70;    // "map"
constexpr std::uint64_t kPoseStream = 0x706f'7365;  // "pose"
constexpr int kStartTries = 64;

Vec2 drawnDirection(Random& rng) {
  const double a = rng.uniform(-kPi, kPi);
  return {std::cos(a), std::sin(a)};
}

}  // namespace

AppliedMapFaults applyMapFaults(const world::FaultSpec& faults, std::uint64_t seed, std::vector<planning::MapObstacle>& map) {
  AppliedMapFaults applied;
  if ((faults.map_shift <= 0 && faults.map_drop <= 0) || map.empty()) return applied;
  Random rng = Random(seed).split(kMapStream);
  std::vector<std::size_t> order(map.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = order.size() - 1; i > 0; --i)  // Fisher-Yates, on the seeded stream
    std::swap(order[i], order[std::min(i, std::size_t(rng.uniform() * double(i + 1)))]);
  std::size_t next = 0;
  if (faults.map_shift > 0) {
    planning::MapObstacle& o = map[order[next++]];
    applied.shifted = true;
    applied.shifted_from = o.rect.center;
    o.rect.center = o.rect.center + drawnDirection(rng) * faults.map_shift;
    applied.shifted_to = o.rect.center;
  }
  const std::size_t drop = std::min(std::size_t(faults.map_drop), map.size() - next);
  std::vector<std::size_t> gone(order.begin() + std::ptrdiff_t(next), order.begin() + std::ptrdiff_t(next + drop));
  std::sort(gone.rbegin(), gone.rend());
  for (std::size_t i : gone) {
    applied.dropped.push_back(map[i].rect.center);
    map.erase(map.begin() + std::ptrdiff_t(i));
  }
  return applied;
}

Pose2 believedStart(const world::FaultSpec& faults, std::uint64_t seed, const planning::PlanningProblem& problem) {
  if (faults.pose_offset <= 0) return problem.start;
  Random rng = Random(seed).split(kPoseStream);
  const std::vector<Circle> srp = planning::srpCircles(problem.obstacles, problem.vehicle.safe_radius);
  for (int k = 0; k < kStartTries; ++k) {
    const Vec2 q = problem.start.position() + drawnDirection(rng) * faults.pose_offset;
    if (planning::standsClear(q, problem, srp)) return {q.x, q.y, problem.start.theta};
  }
  throw Error("[faults] pose_offset: no point " + formatNumber(faults.pose_offset) +
              " m from the start is free in the car's map (" + std::to_string(kStartTries) + " directions drawn)");
}

}  // namespace lightnav::rig
