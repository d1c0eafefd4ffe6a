#pragma once
// The content of an Atlas (internal): the map and what it was built with.
#include "lightnav/vslam/atlas.h"
#include "lightnav/vslam/camera.h"
#include <memory>

#include "map.h"

namespace lightnav::vslam::detail {

struct RelocIndex;

struct AtlasData {
  RgbdCamera camera;
  int levels = 8;
  double scale = 1.2;
  Map map;
  // The relocalisation index of this map, built by the first tracker constructed with the atlas
  // and shared by the copies (reset when the map changes). Not thread-safe.
  mutable std::shared_ptr<const RelocIndex> reloc_index;
};

// A copy of `map` without its bad points (ids renumbered in keyframes and observations) and with
// the tracker's per-frame scratch reset.
Map compactMap(const Map& map);
Map compactMap(Map&& map);  // the same, moving keyframes and points out of `map`

// Access to an Atlas's data for the tracker and the file format.
struct AtlasAccess {
  static const AtlasData& data(const Atlas& a);
  static AtlasData& data(Atlas& a);
  static Atlas make(AtlasData data);
};

}  // namespace lightnav::vslam::detail
