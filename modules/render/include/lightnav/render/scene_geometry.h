#pragma once
// The 3D shape the renderer gives each obstacle of the world model (which only knows footprints and
// heights). Boxes and cylinders are solid from the floor to their height; a table is hollow: a top,
// an apron under it and four legs, so the camera sees through below the apron.
#include "lightnav/world/scenario.h"

namespace lightnav::render {

// Dimensions of a table's parts (m). The top covers the footprint; the legs stand at its corners,
// inset by `overhang`; the apron joins the legs just under the top, flush with their outer faces.
struct TableDimensions {
  double top_thickness = 0.03;
  double overhang = 0.03;        // top edge beyond the legs' and apron's outer faces
  double leg_width = 0.05;       // square legs
  double apron_height = 0.08;    // below the top
  double apron_thickness = 0.02;
};

// The dimensions used for a table obstacle, scaled down for small or low tables so every part fits
// (a 1.0 x 1.0 x 0.75 m table gets the defaults above).
TableDimensions tableDimensionsFor(const world::Obstacle& table);

}  // namespace lightnav::render
