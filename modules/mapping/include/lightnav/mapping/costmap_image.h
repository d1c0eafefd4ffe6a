#pragma once
// costmap.png: the costmap as a colour image (top row = highest y) with a legend column naming the
// colours (lethal, inscribed, inflated cost scale 1..252, free, no information) and a 1 m scale bar.
#include <string>

#include "lightnav/mapping/costmap.h"

namespace lightnav::mapping {

// PNG bytes of the figure, `px_per_cell` pixels per cell side (>= 1).
std::string encodeCostmapPng(const Costmap& costmap, int px_per_cell = 2);
// encodeCostmapPng written atomically to `path`.
void writeCostmapImage(const std::string& path, const Costmap& costmap, int px_per_cell = 2);

}  // namespace lightnav::mapping
