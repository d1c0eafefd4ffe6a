#pragma once
// The scenario's [mapping] section: the options of every mapping algorithm, read and validated
// together so that a key no algorithm knows is an error (docs/scenario-format.md lists them).
#include "lightnav/common/config.h"
#include "lightnav/mapping/band_scan.h"
#include "lightnav/mapping/circle_cover.h"
#include "lightnav/mapping/costmap.h"
#include "lightnav/mapping/grid_builder.h"
#include "lightnav/mapping/obstacle_extraction.h"

namespace lightnav::mapping {

struct MappingOptions {
  GridBuilderOptions grid;
  CostmapOptions costmap;
  ObstacleExtractionOptions extraction;
  CircleCoverOptions circles;
  ScanKeepingOptions kept_scans;

  // Reads every key above from `section`, then rejects any key of the section that nothing read
  // (a caller may read its own keys, e.g. a route, from the same object first). Throws Error
  // "FILE: [mapping] key: ... (expected ...)".
  static MappingOptions loadFrom(ConfigSection& section);
  // loadFrom(config.section("mapping")); the section may be absent (defaults).
  static MappingOptions fromConfig(const Config& config);
};

}  // namespace lightnav::mapping
