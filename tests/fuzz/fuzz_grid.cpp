// libFuzzer target: the grid loaders of a `lightnav map` folder (mapping/grid_files.h): grid.yaml and
// the PGM it names (map_server's format, mapping::loadGrid) and MRPT's grid.gridmap
// (mapping::loadGridMap), then what `run --atlas` does with a loaded grid (the obstacle extraction
// and the costmap's inflation) and saving it again. The input is a folder as an archive
// (fuzz_support.h): "@@ grid.yaml\n<bytes>\n@@ grid.pgm\n<bytes>\n@@ grid.gridmap\n<bytes>".
// lightnav::Error is the expected rejection of a damaged file; any other exception, a crash, a leak
// or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "fuzz_support.h"
#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/mapping/costmap.h"
#include "lightnav/mapping/grid_files.h"
#include "lightnav/mapping/obstacle_extraction.h"

using namespace lightnav;

namespace {

// A loaded grid in use: what the planners take from it, and a save of it.
void useGrid(const mapping::OccupancyGrid& grid, const std::string& dir) {
  (void)grid.countCells(mapping::CellState::Occupied);
  const mapping::MapExtent room{-5, 5, -5, 5};
  (void)mapping::extractObstacles(grid, mapping::ObstacleExtractionOptions{}, room);
  (void)mapping::inflate(grid, mapping::CostmapOptions{});
  mapping::saveGrid(joinPath(dir, "again"), grid);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const std::string& dir = fuzz::ScratchDir::path();
  fuzz::ScratchDir::clear();
  bool gridmap = false;
  for (const auto& [name, bytes] : fuzz::splitArchive(in)) {
    if (!fuzz::safeRelativeName(name) || name.find('/') != std::string::npos) continue;
    fuzz::writeFile(joinPath(dir, name), bytes.data(), bytes.size());
    gridmap = gridmap || name == "grid.gridmap";
  }
  try {
    useGrid(mapping::loadGrid(dir), dir);
  } catch (const Error&) {
  }
  if (gridmap) {
    try {
      useGrid(mapping::loadGridMap(joinPath(dir, "grid.gridmap")), dir);
    } catch (const Error&) {
    }
  }
  return 0;
}
