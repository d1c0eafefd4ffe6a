#pragma once
// The [faults] that make what the car believes differ from the world it drives in: a wrong map
// (map_shift, map_drop) and a wrong start pose (pose_offset). Every draw comes from the scenario
// seed, each fault from a stream of its own, so the same seed gives the same wrong map and start.
#include <cstdint>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/planning/problem.h"
#include "lightnav/world/faults.h"

namespace lightnav::rig {

// What applyMapFaults changed, for the run's metrics.
struct AppliedMapFaults {
  bool shifted = false;
  Vec2 shifted_from, shifted_to;  // the moved obstacle's centre in the true map and in the car's (m)
  std::vector<Vec2> dropped;      // the centres of the obstacles left out (m)
  bool any() const { return shifted || !dropped.empty(); }
};

// The map the car plans on, made wrong: one obstacle, drawn, moved by map_shift in a drawn
// direction; then map_drop others, drawn, left out (all others when the map holds fewer).
AppliedMapFaults applyMapFaults(const world::FaultSpec& faults, std::uint64_t seed, std::vector<planning::MapObstacle>& map);

// Where the car believes it starts: `problem.start`, or with pose_offset a point that far from it in
// a drawn direction, same heading, free in the car's map (inside the walls and outside every SRP
// circle by the safe radius, so the planners can start there). Throws lightnav::Error naming
// [faults] pose_offset when 64 drawn directions give no free point.
Pose2 believedStart(const world::FaultSpec& faults, std::uint64_t seed, const planning::PlanningProblem& problem);

}  // namespace lightnav::rig
