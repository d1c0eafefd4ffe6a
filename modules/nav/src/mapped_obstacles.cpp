#include "lightnav/nav/mapped_obstacles.h"

#include "lightnav/mapping/grid_files.h"
#include "lightnav/mapping/mapping_options.h"
#include "lightnav/mapping/obstacle_extraction.h"

namespace lightnav::nav {

std::vector<planning::MapObstacle> mappedObstacles(const std::string& dir, const world::Scenario& s) {
  const mapping::OccupancyGrid grid = mapping::loadGrid(dir);
  const mapping::MappingOptions options = mapping::MappingOptions::fromConfig(s.config);
  const mapping::MapExtent room{-s.room.size_x / 2, s.room.size_x / 2, -s.room.size_y / 2, s.room.size_y / 2};
  std::vector<planning::MapObstacle> out;
  for (const mapping::ExtractedObstacle& o : mapping::extractObstacles(grid, options.extraction, room))
    out.push_back({o.rect, false});
  return out;
}

}  // namespace lightnav::nav
