#pragma once
// Shortest paths on a costmap (costmap.h) from one start cell to every cell it can reach, as a global
// planner on a grid does (Nav2's NavFn): 8-connected Dijkstra whose step cost is its length (m) times
// 1 + cost_weight * cost / 252, so paths keep away from obstacles where the room allows. Only cells
// whose cost is below `max_cost` are passable: by default, what is neither lethal, inscribed nor
// unknown. The exploring car plans on the map built so far with it (studies/exploration.h).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/mapping/costmap.h"

namespace lightnav::mapping {

struct CostmapPathOptions {
  std::uint8_t max_cost = cost::kInscribed;  // passable: cost < max_cost
  double cost_weight = 3.0;                  // extra path cost at cost 252, per metre (m/m)
};

class CostmapPaths {
 public:
  // Every cell's path cost from the cell holding `start` (passable or not: a car already there can
  // leave it). A start outside the costmap reaches nothing.
  CostmapPaths(const Costmap& costmap, const Vec2& start, const CostmapPathOptions& options = {});

  bool cellOf(const Vec2& p, int& cx, int& cy) const;
  Vec2 cellCenter(int cx, int cy) const;
  bool reachable(int cx, int cy) const;
  // The path cost to the cell (m, weighted as above); infinity when not reachable.
  double cost(int cx, int cy) const;
  bool passable(int cx, int cy) const;
  // The cell centres from the start to (cx, cy), shortened by line of sight (a corner is dropped when
  // the straight segment past it crosses passable cells only); empty when not reachable.
  std::vector<Vec2> pathTo(int cx, int cy) const;
  // True when the straight segment a-b crosses passable cells only (sampled at a third of a cell).
  bool lineIsPassable(const Vec2& a, const Vec2& b) const;
  const Costmap& costmap() const { return costmap_; }

 private:
  Costmap costmap_;
  CostmapPathOptions options_;
  std::vector<double> cost_;
  std::vector<std::int32_t> parent_;  // -1: the start or not reached
  std::size_t index(int cx, int cy) const { return std::size_t(cy) * std::size_t(costmap_.width) + std::size_t(cx); }
  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < costmap_.width && cy < costmap_.height; }
};

}  // namespace lightnav::mapping
