#pragma once
// The waypoints of a random walker ([obstacle.NAME] walk = R): a random-waypoint walk inside the disc of
// radius R around the obstacle's centre, each leg clear of the room's static obstacles, drawn once at
// load time from the scenario seed so that the walker is an ordinary moving obstacle afterwards (the
// simulator, the renderer and the truth all follow its path).
#include <string>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/common/random.h"
#include "lightnav/world/scenario.h"

namespace lightnav::world {

// A walk's legs are at least this long (m): shorter ones look like jitter, not walking. A walk's
// radius below it leaves no room for legs.
constexpr double kMinWalkLeg = 0.3;

// The walk of `walker` (centre, walk_radius, speed, footprint set) long enough to last `duration`
// seconds at its speed, among the static obstacles of `others`. When no leg from some waypoint stays
// clear of them, fails as `config`'s [section] walk.
std::vector<Vec2> randomWalkPath(const Obstacle& walker, const std::vector<Obstacle>& others, double duration,
                                 Random rng, const Config& config, const std::string& section);

}  // namespace lightnav::world
