#pragma once
// Colour of every pixel from the surface its ray hit: the surface's decoration texture, sampled at
// the hit point from the mip level that matches the pixel's footprint (so far walls do not shimmer),
// times a Lambert factor for one fixed light from above (ambient + diffuse * max(0, n.l)).
#include <cstdint>
#include <vector>

#include "scene.h"
#include "view.h"

namespace lightnav::render::detail {

class SurfaceShader {
 public:
  // The surfaces of `scene` at time t seen from `view` (texture mapping and shading per surface).
  void prepare(const Scene& scene, const View& view, double t);
  // Colour of row r, one packed R | G << 8 | B << 16 per pixel. rgbRow must not overlap the other
  // arrays (restrict: the compiler then keeps the current surface's data in registers).
  void shadeRow(int r, const PixelRays& rays, const View& view, const float* depthRow,
                const std::uint32_t* surfaceRow, std::uint32_t* __restrict rgbRow) const;

 private:
  struct Surface {
    const Material* material = nullptr;
    Vec3f au, av;          // level-0 texel coordinates: u = p.au + u0, v = p.av + v0 (p world)
    float u0 = 0, v0 = 0;
    float uAtCamera = 0, vAtCamera = 0;  // u and v at the camera position: u = uAtCamera + t * (d.au)
    Vec3f normal;          // outward unit normal (world)
    std::uint32_t shade = 256;  // Lambert factor of that normal (256 = 1)
    float texelsPerMetre = 1;
    bool cylinderSide = false;
    float axisX = 0, axisY = 0, radius = 0, height = 0;  // cylinder side: axis position, size
  };
  // What every pixel of a row shares.
  struct RowFrame {
    Vec3f base;          // ray of the row without its column's share
    float length2 = 1;   // 1 + yn^2: |d|^2 without the column's xn^2
    float invFx = 1;
  };
  // Pixels [c0, c1) of a row, all on plane surface s.
  void shadePlaneRun(const Surface& s, const RowFrame& row, const View& view, const float* xnRow,
                     const float* depthRow, int c0, int c1, std::uint32_t* __restrict rgbRow) const;
  std::uint32_t shadeCylinderPixel(const Surface& s, const RowFrame& row, const View& view, float xn, float t) const;

  std::vector<Surface> surfaces_;
};

}  // namespace lightnav::render::detail
