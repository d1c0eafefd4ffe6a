#pragma once
// Random rooms for the comparison study (`lightnav generate`, `lightnav bench --random`): K tables of
// random size, position and yaw in a square room whose side grows with sqrt(K) (constant density),
// a start and a goal in free space. A collision-free path is guaranteed by construction: every
// table's SRP safety circle (half-diagonal + r_s) keeps `min_gap` from every other circle and from
// the walls' r_s margin, so the free space of the car's centre is connected. Deterministic in the seed.
#include <cstdint>

#include "lightnav/world/scenario.h"

namespace lightnav::world {

struct RoomGeneratorOptions {
  int tables = 9;                 // K, number of tables
  double density = 0.09;          // tables per m^2 (the paper room: 9 in 10 m x 10 m); side = sqrt(K / density)
  double min_table_size = 0.4;    // smallest table length or width (m)
  double max_table_size = 1.2;    // largest table length or width (m)
  double min_gap = 0.4;           // free gap between safety circles, and to the walls' margin (m)
  double endpoint_margin = 0.3;   // start and goal keep this much beyond every safety circle (m)
  double min_start_goal = 0.5;    // start-goal distance at least this fraction of the room side
  int max_attempts = 20000;       // attempts to place the tables, per placement
  int placements = 20;            // placements from scratch before giving up (a dense K cannot fit)
};

// Room `index` of the sequence for `seed` (each room depends only on seed and index, so shards and
// repeated calls agree). Throws lightnav::Error if the tables do not fit.
Scenario generateRandomRoom(const RoomGeneratorOptions& options, std::uint64_t seed, int index);

}  // namespace lightnav::world
