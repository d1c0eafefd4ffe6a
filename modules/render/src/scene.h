#pragma once
// The renderer's 3D scene, built once from a scenario: the room (floor, ceiling, four walls), one
// solid per obstacle (boxes in the obstacle's own frame, or a vertical cylinder) and the decoration
// textures of all of them. Surfaces are numbered: the six room faces first, then each solid's
// faces (a box part has six: -x, +x, -y, +y, -z, +z of its local frame; a cylinder: side, top).
#include <cstdint>
#include <vector>

#include "lightnav/world/scenario.h"
#include "texture.h"

namespace lightnav::render::detail {

// An axis-aligned box in a solid's local frame (m): origin at the obstacle's footprint centre on
// the floor, x along its yaw axis, z up.
struct AxisBox {
  float lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
};

// A texture and how many of its level-0 texels make a metre along its two axes.
struct Material {
  Texture texture;
  float texelsPerMetreU = 1, texelsPerMetreV = 1;
};

enum RoomFace : std::uint32_t { kFloor = 0, kCeiling, kWestWall, kEastWall, kSouthWall, kNorthWall, kRoomFaceCount };

struct Solid {
  world::Obstacle obstacle;  // its pose at time t: centerAt(t), yaw
  bool cylinder = false;
  AxisBox bounds;            // the whole solid
  std::vector<AxisBox> parts;   // boxes (a table: top, four apron boards, four legs)
  std::vector<int> partMaterial;
  float radius = 0, height = 0;  // cylinder
  int sideMaterial = 0, capMaterial = 0;
  std::uint32_t firstSurface = 0;
};

struct Scene {
  world::Room room;
  std::vector<Material> materials;
  int roomMaterial[kRoomFaceCount] = {};
  std::vector<Solid> solids;
  std::uint32_t surfaceCount = kRoomFaceCount;
};

// Geometry from the world model (tables per tableDimensionsFor) and decoration drawn from the
// scenario seed.
Scene buildScene(const world::Scenario& scenario);

}  // namespace lightnav::render::detail
