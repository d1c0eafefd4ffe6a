#pragma once
// Visibility: for every pixel, the nearest surface its ray meets and the z-depth of the hit.
//
// The room is a box the camera is inside, so every ray leaves it through exactly one face: three
// slab distances and a minimum. Obstacles are drawn over that, each only over the screen rectangle
// its bounding box projects to (clipped at the camera's near plane), nearest first so that hidden
// ones fail the bounding-box test early. Rays are intersected analytically in the obstacle's own
// frame (boxes are axis-aligned there; cylinders are vertical), so depth is exact to float precision.
#include <cstdint>
#include <vector>

#include "scene.h"
#include "view.h"

namespace lightnav::render::detail {

class RayCaster {
 public:
  // Prepares the view at time t (moving obstacles at their pose at t): obstacles in front of the
  // camera, their screen rectangles, nearest first.
  void prepare(const Scene& scene, const PixelRays& rays, const View& view, double t);
  // Fills one row: depth (m, z-depth of the nearest hit) and surface (its surface id) per pixel.
  // Rows are independent (the renderer casts them one at a time, while the row is in cache).
  void castRow(int r, const PixelRays& rays, const View& view, float* depthRow, std::uint32_t* surfaceRow) const;

 private:
  // A solid prepared for one frame: the camera in the solid's frame, box bounds relative to it.
  struct Slabs {
    float lo[3], hi[3];  // box corner coordinates minus the camera position (local frame)
  };
  // Four boxes side by side (lo[axis][box]) for one four-wide slab test; unused lanes hold an empty
  // box far away that no ray meets.
  struct Slabs4 {
    alignas(16) float lo[3][4];
    alignas(16) float hi[3][4];
  };
  struct PreparedSolid {
    const Solid* solid = nullptr;
    Vec3f origin, right, down, forward;  // camera in the solid's local frame
    int c0 = 0, c1 = -1, r0 = 0, r1 = -1;  // screen rectangle (inclusive)
    float distance2 = 0;
    std::size_t bounds = 0;      // in slabs_: the solid's bounds
    std::size_t firstSlab4 = 0;  // in slabs4_: the solid's parts, four per entry
    int chunks = 0;              // entries in slabs4_
  };
  void castRoomRow(int r, const PixelRays& rays, const View& view, float* depthRow, std::uint32_t* surfaceRow) const;
  bool prepareSolid(const Solid& solid, const PixelRays& rays, const View& view, double t, PreparedSolid& out);
  void castSolidRow(const PreparedSolid& p, int r, const PixelRays& rays, float* depthRow, std::uint32_t* surfaceRow) const;
  // The exact test of one ray (direction d in the solid's frame, ix iy iz the inverses of its
  // components) that meets the solid's bounds nearer than `depth`: keeps the nearest hit of its
  // parts in depth and surface.
  void intersectPixel(const PreparedSolid& p, const Vec3f& d, float ix, float iy, float iz, float& depth,
                      std::uint32_t& surface) const;

  const Scene* scene_ = nullptr;
  std::vector<PreparedSolid> prepared_;
  std::vector<Slabs> slabs_;
  std::vector<Slabs4> slabs4_;
};

}  // namespace lightnav::render::detail
