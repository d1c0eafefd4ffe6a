#pragma once
// Grid files. `grid.pgm` + `grid.yaml` follow ROS map_server: a binary PGM (P5, maxval 255, top row =
// highest y) in trinary mode (254 free, 0 occupied, 205 unknown) and a YAML with image, mode,
// resolution, origin [x, y, yaw], negate, occupied_thresh, free_thresh. `.gridmap` is MRPT's
// COccupancyGridMap2D serialization, gzip-compressed as MRPT's CFileGZOutputStream writes it (MRPT's
// tools read it). Every file is written atomically; bad files raise lightnav::Error with one line
// "PATH: what is wrong".
#include <string>

#include "lightnav/mapping/occupancy_grid.h"

namespace lightnav::mapping {

// Writes DIR/grid.pgm, DIR/grid.yaml and DIR/grid.gridmap (DIR is created if needed).
void saveGrid(const std::string& dir, const OccupancyGrid& grid);
// Reads DIR/grid.yaml and the image it names.
OccupancyGrid loadGrid(const std::string& dir);

// map_server pair under explicit names; the YAML's `image` is the PGM's file name relative to it.
void saveMapServerGrid(const std::string& yamlPath, const std::string& pgmPath, const OccupancyGrid& grid);
// Occupancy of a loaded cell: map_server's p = (255 - v) / 255 (negate 0) or v / 255 (negate 1), so
// states under the file's thresholds are what map_server would read. yaw must be 0.
OccupancyGrid loadMapServerGrid(const std::string& yamlPath);

void saveGridMap(const std::string& path, const OccupancyGrid& grid);
// Probabilities come back at MRPT's cell precision (8-bit log-odds); thresholds are the defaults.
OccupancyGrid loadGridMap(const std::string& path);

}  // namespace lightnav::mapping
