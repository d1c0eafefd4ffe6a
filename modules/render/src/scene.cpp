#include "scene.h"

#include <algorithm>
#include <cmath>

#include "decoration.h"
#include "lightnav/common/random.h"
#include "lightnav/render/scene_geometry.h"

namespace lightnav::render::detail {
namespace {

// Random streams of the scene's decoration (independent of the frames' noise streams).
constexpr std::uint64_t kDecorationStream = 0x4445434fULL;  // "DECO"

// Decoration resolution: about 5 mm per texel on walls (what a pixel covers at 2.3 m), 1 cm on the
// floor (seen at a slant from 0.25 m, its pixels cover more of it) and 2 cm on the ceiling; sides
// rounded up to powers of two and capped for large rooms. Texture memory matters: it is what the
// shading loop waits for.
constexpr double kWallTexel = 0.005, kFloorTexel = 0.01, kCeilingTexel = 0.02;
constexpr int kMaxTextureSide = 2048;

int powerOfTwoAtLeast(double v, int lo, int hi) {
  int p = lo;
  while (p < v && p < hi) p *= 2;
  return p;
}

AxisBox box(double x0, double x1, double y0, double y1, double z0, double z1) {
  AxisBox b;
  b.lo[0] = float(x0), b.hi[0] = float(x1);
  b.lo[1] = float(y0), b.hi[1] = float(y1);
  b.lo[2] = float(z0), b.hi[2] = float(z1);
  return b;
}

int addMaterial(Scene& scene, const RgbImage& image, double texelsPerMetreU, double texelsPerMetreV) {
  Material m;
  m.texture = Texture(image);
  m.texelsPerMetreU = float(texelsPerMetreU);
  m.texelsPerMetreV = float(texelsPerMetreV);
  scene.materials.push_back(std::move(m));
  return int(scene.materials.size()) - 1;
}

void addParts(Solid& s, const std::vector<AxisBox>& parts, int material) {
  for (const auto& p : parts) {
    s.parts.push_back(p);
    s.partMaterial.push_back(material);
  }
}

// A table: the top over the whole footprint, four legs inset by the overhang, and four apron
// boards between the legs just under the top, flush with the legs' outer faces.
void buildTable(Solid& s, int wood, int metal) {
  const auto& o = s.obstacle;
  const TableDimensions d = tableDimensionsFor(o);
  const double L = o.length / 2, W = o.width / 2, H = o.height;
  const double under = H - d.top_thickness;        // underside of the top
  const double apronBottom = under - d.apron_height;
  const double xo = L - d.overhang, yo = W - d.overhang;  // outer faces of legs and apron
  const double lw = d.leg_width, at = d.apron_thickness;
  addParts(s, {box(-L, L, -W, W, under, H)}, wood);
  addParts(s,
           {box(-xo + lw, xo - lw, yo - at, yo, apronBottom, under), box(-xo + lw, xo - lw, -yo, -yo + at, apronBottom, under),
            box(xo - at, xo, -yo + lw, yo - lw, apronBottom, under), box(-xo, -xo + at, -yo + lw, yo - lw, apronBottom, under)},
           wood);
  addParts(s,
           {box(xo - lw, xo, yo - lw, yo, 0, under), box(-xo, -xo + lw, yo - lw, yo, 0, under),
            box(xo - lw, xo, -yo, -yo + lw, 0, under), box(-xo, -xo + lw, -yo, -yo + lw, 0, under)},
           metal);
  s.bounds = box(-L, L, -W, W, 0, H);
}

}  // namespace

Scene buildScene(const world::Scenario& scenario) {
  Scene scene;
  scene.room = scenario.room;
  const world::Room& room = scenario.room;
  const Random deco = Random(scenario.seed).split(kDecorationStream);
  std::uint64_t stream = 0;
  auto nextRng = [&] { return deco.split(stream++); };

  // Floor and ceiling: texel column 0 at min x, row 0 at max y.
  {
    const int w = powerOfTwoAtLeast(room.size_x / kFloorTexel, 64, kMaxTextureSide);
    const int h = powerOfTwoAtLeast(room.size_y / kFloorTexel, 64, kMaxTextureSide);
    Random rng = nextRng();
    scene.roomMaterial[kFloor] = addMaterial(scene, paintFloor(rng, room.size_x, room.size_y, w, h), w / room.size_x, h / room.size_y);
  }
  {
    const int w = powerOfTwoAtLeast(room.size_x / kCeilingTexel, 64, kMaxTextureSide);
    const int h = powerOfTwoAtLeast(room.size_y / kCeilingTexel, 64, kMaxTextureSide);
    Random rng = nextRng();
    scene.roomMaterial[kCeiling] = addMaterial(scene, paintCeiling(rng, room.size_x, room.size_y, w, h), w / room.size_x, h / room.size_y);
  }
  // Walls in RoomFace order: west and east span y, south and north span x.
  for (std::uint32_t face = kWestWall; face <= kNorthWall; ++face) {
    const double length = (face == kWestWall || face == kEastWall) ? room.size_y : room.size_x;
    const int w = powerOfTwoAtLeast(length / kWallTexel, 64, kMaxTextureSide);
    const int h = powerOfTwoAtLeast(room.wall_height / kWallTexel, 64, kMaxTextureSide / 2);
    Random rng = nextRng();
    scene.roomMaterial[face] = addMaterial(scene, paintWall(rng, length, room.wall_height, w, h), w / length, h / room.wall_height);
  }

  // Obstacles: each gets its own decoration, so no two look alike.
  constexpr int kMaterialSide = 256;
  constexpr double kMaterialTexelsPerMetre = 256;  // a 256-texel tile covers 1 m
  for (const auto& o : scenario.obstacles) {
    Solid s;
    s.obstacle = o;
    s.firstSurface = scene.surfaceCount;
    Random rng = nextRng();
    switch (o.shape) {
      case world::ObstacleShape::Table: {
        const int wood = addMaterial(scene, paintWood(rng, kMaterialSide, kMaterialTexelsPerMetre),
                                     kMaterialTexelsPerMetre, kMaterialTexelsPerMetre);
        const int metal = addMaterial(scene, paintMetal(rng, 64), kMaterialTexelsPerMetre, kMaterialTexelsPerMetre);
        buildTable(s, wood, metal);
        break;
      }
      case world::ObstacleShape::Box: {
        const int card = addMaterial(scene, paintCardboard(rng, kMaterialSide, kMaterialTexelsPerMetre),
                                     kMaterialTexelsPerMetre, kMaterialTexelsPerMetre);
        addParts(s, {box(-o.length / 2, o.length / 2, -o.width / 2, o.width / 2, 0, o.height)}, card);
        s.bounds = s.parts[0];
        break;
      }
      case world::ObstacleShape::Cylinder: {
        s.cylinder = true;
        s.radius = float(o.length / 2);
        s.height = float(o.height);
        const int dw = 512, dh = 256;
        s.sideMaterial = addMaterial(scene, paintDrum(rng, dw, dh), dw / (2 * kPi * s.radius), dh / o.height);
        s.capMaterial = addMaterial(scene, paintMetal(rng, 64), kMaterialTexelsPerMetre, kMaterialTexelsPerMetre);
        s.bounds = box(-s.radius, s.radius, -s.radius, s.radius, 0, o.height);
        break;
      }
    }
    scene.surfaceCount += s.cylinder ? 2 : std::uint32_t(6 * s.parts.size());
    scene.solids.push_back(std::move(s));
  }
  return scene;
}

}  // namespace lightnav::render::detail
