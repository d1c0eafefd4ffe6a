#pragma once
// Procedural, seed-determined decoration of the scene's surfaces, painted once when the scene is
// built: walls (brick-like wallpaper, skirting board, a dado band of patterned panels, murals,
// posters with text, TV screens), a tiled floor with rugs, a ceiling of panels and lights, and the
// materials of the obstacles (wood, metal, cardboard, painted drums). Rich in corners and texture at
// every scale so that a feature detector finds plenty in every view. Every random choice comes from
// the Random passed in. Image sides are powers of two (the renderer's textures need them).
#include "lightnav/common/random.h"
#include "texture.h"

namespace lightnav::render::detail {

// A wall seen from inside the room: texel column 0 at the wall's left end, row 0 at its top.
RgbImage paintWall(Random& rng, double lengthM, double heightM, int width, int height);
// The floor seen from above: column 0 at the room's min x, row 0 at its max y.
RgbImage paintFloor(Random& rng, double sizeXM, double sizeYM, int width, int height);
RgbImage paintCeiling(Random& rng, double sizeXM, double sizeYM, int width, int height);
// Tileable materials (they repeat over a surface); `texelsPerMetre` sets the size of their details.
RgbImage paintWood(Random& rng, int size, double texelsPerMetre);
RgbImage paintMetal(Random& rng, int size);
RgbImage paintCardboard(Random& rng, int size, double texelsPerMetre);
// Wraps once around a vertical cylinder: columns along the circumference, row 0 at the top.
RgbImage paintDrum(Random& rng, int width, int height);

}  // namespace lightnav::render::detail
