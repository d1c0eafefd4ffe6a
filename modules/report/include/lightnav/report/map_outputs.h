#pragma once
// The files of `lightnav map` (docs/mapping.md): the grid (grid.pgm + grid.yaml, the ROS
// map_server pair, and MRPT's grid.gridmap), costmap.png, obstacles.csv (the extracted rectangles
// and their SRP circles), route.csv, trajectory.csv (true and estimated poses), map.png (the
// estimated drive over the true room) and metrics.json, last: its presence marks a complete folder.
// Each file is written atomically.
#include <string>
#include <vector>

#include "lightnav/mapping/map_evaluation.h"
#include "lightnav/mapping/mapping_options.h"
#include "lightnav/studies/mapping_drive.h"

namespace lightnav::report {

std::string mapMetricsJson(const world::Scenario& s, const studies::MappingDriveResult& r,
                           const std::vector<mapping::ExtractedObstacle>& found, const mapping::MapEvaluation& e);
std::string obstaclesCsv(const std::vector<mapping::ExtractedObstacle>& found, const mapping::CircleCoverOptions& circles);

// The map a drive built, against the scenario's truth: the obstacles extracted from its grid and the
// evaluation (occupied IoU, coverage, obstacle errors).
struct MapResult {
  std::vector<mapping::ExtractedObstacle> found;
  mapping::MapEvaluation evaluation;
};
MapResult evaluateMapDrive(const world::Scenario& s, const studies::MappingDriveResult& r,
                           const mapping::MappingOptions& options);

void writeMapOutputs(const std::string& dir, const world::Scenario& s, const studies::MappingDriveResult& r,
                     const mapping::MappingOptions& options, const MapResult& m);

}  // namespace lightnav::report
