#include "lightnav/render/scene_geometry.h"

#include <algorithm>

namespace lightnav::render {

TableDimensions tableDimensionsFor(const world::Obstacle& table) {
  // The defaults suit a 1.0 x 1.0 x 0.75 m table; smaller tables get proportionally thinner parts.
  const double scale = std::min({1.0, std::min(table.length, table.width) / 1.0, table.height / 0.75});
  TableDimensions d;
  d.top_thickness *= scale;
  d.overhang *= scale;
  d.leg_width *= scale;
  d.apron_height *= scale;
  d.apron_thickness *= scale;
  return d;
}

}  // namespace lightnav::render
