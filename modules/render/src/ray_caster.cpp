#include "ray_caster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lightnav::render::detail {
namespace {

// Hits nearer than this along the ray (z-depth, m) are ignored: a ray never meets the surface it
// starts on, and the sensor's minimum range is far larger.
constexpr float kMinHitDepth = 1e-5f;
// Box corners nearer than this to the camera plane are clipped away before projecting (m).
constexpr double kNearPlane = 1e-3;
// The corner of an unused lane's box (relative to the camera, m): a point so far away that its slab
// distances are huge or infinite, never a hit; finite, so no 0 * inf = NaN either.
constexpr float kEmptyBoxCoordinate = 1e30f;

// A zero direction component would give 0 * inf = NaN in the slab test; a tiny one gives the right
// answer (the slab is never left along that axis).
inline float nonZero(float v) { return v == 0.f ? 1e-20f : v; }

// Entry and exit distances of a ray (inverse direction ix, iy, iz) through a box given relative to
// the ray's origin. The ray meets the box iff tNear <= tFar and tFar > 0.
inline void slab(const float lo[3], const float hi[3], float ix, float iy, float iz, float& tNear, float& tFar) {
  const float ax = lo[0] * ix, bx = hi[0] * ix;
  const float ay = lo[1] * iy, by = hi[1] * iy;
  const float az = lo[2] * iz, bz = hi[2] * iz;
  tNear = std::max(std::max(std::min(ax, bx), std::min(ay, by)), std::min(az, bz));
  tFar = std::min(std::min(std::max(ax, bx), std::max(ay, by)), std::max(az, bz));
}

// The face a ray enters a box by: 2 * axis + (1 if it is the axis' high face). The entry axis is the
// one whose entry distance is the largest.
inline std::uint32_t entryFace(const float lo[3], const float hi[3], float ix, float iy, float iz) {
  const float nx = std::min(lo[0] * ix, hi[0] * ix);
  const float ny = std::min(lo[1] * iy, hi[1] * iy);
  const float nz = std::min(lo[2] * iz, hi[2] * iz);
  if (nx >= ny && nx >= nz) return ix < 0 ? 1u : 0u;
  if (ny >= nz) return iy < 0 ? 3u : 2u;
  return iz < 0 ? 5u : 4u;
}

Vec3f toLocal(Vec3f v, float c, float s) { return {c * v.x + s * v.y, -s * v.x + c * v.y, v.z}; }

// The nearest entry distance (> kMinHitDepth, < limit) of a ray into any of four boxes, and which
// box; +inf if it meets none that near.
template <class Slabs4>
float nearestEntry(const Slabs4& b, float ix, float iy, float iz, float limit, int& lane) {
  float tNear[4];
  int hits = 0;
#if defined(__SSE2__)
  __m128 nearV = _mm_set1_ps(-1e30f), farV = _mm_set1_ps(1e30f);
  const float inv[3] = {ix, iy, iz};
  for (int a = 0; a < 3; ++a) {
    const __m128 i = _mm_set1_ps(inv[a]);
    const __m128 t1 = _mm_mul_ps(_mm_load_ps(b.lo[a]), i), t2 = _mm_mul_ps(_mm_load_ps(b.hi[a]), i);
    nearV = _mm_max_ps(nearV, _mm_min_ps(t1, t2));
    farV = _mm_min_ps(farV, _mm_max_ps(t1, t2));
  }
  const __m128 meets = _mm_and_ps(_mm_and_ps(_mm_cmple_ps(nearV, farV), _mm_cmpgt_ps(nearV, _mm_set1_ps(kMinHitDepth))),
                                  _mm_cmplt_ps(nearV, _mm_set1_ps(limit)));
  hits = _mm_movemask_ps(meets);
  if (hits == 0) return std::numeric_limits<float>::infinity();  // the common case: a miss
  _mm_storeu_ps(tNear, nearV);
#else
  for (int k = 0; k < 4; ++k) {
    const float lo[3] = {b.lo[0][k], b.lo[1][k], b.lo[2][k]}, hi[3] = {b.hi[0][k], b.hi[1][k], b.hi[2][k]};
    float tFar;
    slab(lo, hi, ix, iy, iz, tNear[k], tFar);
    if (tNear[k] <= tFar && tNear[k] > kMinHitDepth && tNear[k] < limit) hits |= 1 << k;
  }
#endif
  float best = std::numeric_limits<float>::infinity();
  lane = 0;
  for (int k = 0; k < 4; ++k)
    if ((hits >> k & 1) && tNear[k] < best) {
      best = tNear[k];
      lane = k;
    }
  return best;
}

}  // namespace

void RayCaster::prepare(const Scene& scene, const PixelRays& rays, const View& view, double t) {
  scene_ = &scene;
  prepared_.clear();
  slabs_.clear();
  slabs4_.clear();
  for (const auto& solid : scene.solids) {
    PreparedSolid p;
    if (prepareSolid(solid, rays, view, t, p)) prepared_.push_back(p);
  }
  // Nearest first: a farther solid hidden behind a nearer one then fails its bounds test at once.
  std::sort(prepared_.begin(), prepared_.end(),
            [](const PreparedSolid& a, const PreparedSolid& b) { return a.distance2 < b.distance2; });
}

void RayCaster::castRow(int r, const PixelRays& rays, const View& view, float* depthRow, std::uint32_t* surfaceRow) const {
  castRoomRow(r, rays, view, depthRow, surfaceRow);
  for (const auto& p : prepared_)
    if (r >= p.r0 && r <= p.r1) castSolidRow(p, r, rays, depthRow, surfaceRow);
}

void RayCaster::castRoomRow(int r, const PixelRays& rays, const View& view, float* zrow, std::uint32_t* srow) const {
  const world::Room& room = scene_->room;
  const Vec3f o = view.origin;
  const float lo[3] = {float(room.minX()) - o.x, float(room.minY()) - o.y, -o.z};
  const float hi[3] = {float(room.maxX()) - o.x, float(room.maxY()) - o.y, float(room.wall_height) - o.z};
  const int W = rays.width;
  const Vec3f base = view.rowBase(rays.yn[r]);
  // Branch-free so that the compiler vectorises it (four pixels per SSE instruction).
  for (int c = 0; c < W; ++c) {
    const float dx = base.x + rays.xn[c] * view.right.x;
    const float dy = base.y + rays.xn[c] * view.right.y;
    const float dz = base.z + rays.xn[c] * view.right.z;
    const float ix = 1.f / nonZero(dx), iy = 1.f / nonZero(dy), iz = 1.f / nonZero(dz);
    // Inside the room the exit distance along each axis is the larger of its two slab planes.
    const float tx = std::max(lo[0] * ix, hi[0] * ix);
    const float ty = std::max(lo[1] * iy, hi[1] * iy);
    const float tz = std::max(lo[2] * iz, hi[2] * iz);
    const bool zFirst = (tz <= tx) & (tz <= ty);
    const bool xFirst = !zFirst & (tx <= ty);
    const std::uint32_t zFace = dz < 0 ? kFloor : kCeiling;
    const std::uint32_t xFace = dx < 0 ? kWestWall : kEastWall;
    const std::uint32_t yFace = dy < 0 ? kSouthWall : kNorthWall;
    zrow[c] = std::min(tz, std::min(tx, ty));
    srow[c] = zFirst ? zFace : (xFirst ? xFace : yFace);
  }
}

bool RayCaster::prepareSolid(const Solid& solid, const PixelRays& rays, const View& view, double t, PreparedSolid& p) {
  const Vec2 centre = solid.obstacle.centerAt(t);
  const float c = float(std::cos(solid.obstacle.yaw)), s = float(std::sin(solid.obstacle.yaw));
  p.solid = &solid;
  p.origin = toLocal(view.origin - Vec3f{float(centre.x), float(centre.y), 0.f}, c, s);
  p.right = toLocal(view.right, c, s);
  p.down = toLocal(view.down, c, s);
  p.forward = toLocal(view.forward, c, s);
  p.distance2 = dot(p.origin, p.origin);

  // Screen rectangle of the bounds: project the corners in front of the near plane and the points
  // where box edges cross it (the projection of a convex solid is the hull of those).
  const AxisBox& b = solid.bounds;
  double camera[8][3];
  for (int k = 0; k < 8; ++k) {
    const double q[3] = {(k & 1) ? b.hi[0] : b.lo[0], (k & 2) ? b.hi[1] : b.lo[1], (k & 4) ? b.hi[2] : b.lo[2]};
    const double rel[3] = {q[0] - p.origin.x, q[1] - p.origin.y, q[2] - p.origin.z};
    camera[k][0] = rel[0] * p.right.x + rel[1] * p.right.y + rel[2] * p.right.z;
    camera[k][1] = rel[0] * p.down.x + rel[1] * p.down.y + rel[2] * p.down.z;
    camera[k][2] = rel[0] * p.forward.x + rel[1] * p.forward.y + rel[2] * p.forward.z;
  }
  double uMin = 1e30, uMax = -1e30, vMin = 1e30, vMax = -1e30;
  auto include = [&](double x, double y, double z) {
    const double u = rays.cx + rays.fx * x / z, v = rays.cy + rays.fy * y / z;
    uMin = std::min(uMin, u), uMax = std::max(uMax, u);
    vMin = std::min(vMin, v), vMax = std::max(vMax, v);
  };
  for (int k = 0; k < 8; ++k)
    if (camera[k][2] >= kNearPlane) include(camera[k][0], camera[k][1], camera[k][2]);
  for (int k = 0; k < 8; ++k) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int m = k | bit;
      if (m == k) continue;  // each edge once: from the corner without the bit to the one with it
      const double za = camera[k][2], zb = camera[m][2];
      if ((za < kNearPlane) == (zb < kNearPlane)) continue;
      const double f = (kNearPlane - za) / (zb - za);
      include(camera[k][0] + f * (camera[m][0] - camera[k][0]), camera[k][1] + f * (camera[m][1] - camera[k][1]),
              kNearPlane);
    }
  }
  if (uMin > uMax) return false;  // wholly behind the camera
  p.c0 = int(std::max(0.0, std::floor(std::max(uMin, -1e9)) - 1));
  p.c1 = int(std::min(double(rays.width - 1), std::ceil(std::min(uMax, 1e9)) + 1));
  p.r0 = int(std::max(0.0, std::floor(std::max(vMin, -1e9)) - 1));
  p.r1 = int(std::min(double(rays.height - 1), std::ceil(std::min(vMax, 1e9)) + 1));
  if (p.c0 > p.c1 || p.r0 > p.r1) return false;

  // The solid's bounds, and its parts four by four, relative to the camera.
  const float o[3] = {p.origin.x, p.origin.y, p.origin.z};
  p.bounds = slabs_.size();
  Slabs bounds;
  for (int a = 0; a < 3; ++a) {
    bounds.lo[a] = solid.bounds.lo[a] - o[a];
    bounds.hi[a] = solid.bounds.hi[a] - o[a];
  }
  slabs_.push_back(bounds);
  p.firstSlab4 = slabs4_.size();
  const int parts = int(solid.parts.size());
  for (int first = 0; first < parts; first += 4) {
    Slabs4 four;
    for (int lane = 0; lane < 4; ++lane) {
      const bool used = first + lane < parts;
      for (int a = 0; a < 3; ++a) {
        four.lo[a][lane] = used ? solid.parts[std::size_t(first + lane)].lo[a] - o[a] : kEmptyBoxCoordinate;
        four.hi[a][lane] = used ? solid.parts[std::size_t(first + lane)].hi[a] - o[a] : kEmptyBoxCoordinate;
      }
    }
    slabs4_.push_back(four);
  }
  p.chunks = int(slabs4_.size() - p.firstSlab4);
  return true;
}

void RayCaster::castSolidRow(const PreparedSolid& p, int r, const PixelRays& rays, float* zrow,
                             std::uint32_t* srow) const {
  const Slabs& bounds = slabs_[p.bounds];
  {
    const Vec3f base = p.forward + rays.yn[r] * p.down;
    int c = p.c0;
#if defined(__SSE2__)
    // Four pixels at a time against the solid's bounds: most pixels of the screen rectangle miss
    // them or are hidden, and skip the exact test.
    const __m128 bx = _mm_set1_ps(base.x), by = _mm_set1_ps(base.y), bz = _mm_set1_ps(base.z);
    const __m128 rx = _mm_set1_ps(p.right.x), ry = _mm_set1_ps(p.right.y), rz = _mm_set1_ps(p.right.z);
    const __m128 zero = _mm_setzero_ps(), one = _mm_set1_ps(1.f), tiny = _mm_set1_ps(1e-20f);
    auto inverse = [&](__m128 v) {  // 1 / nonZero(v)
      const __m128 isZero = _mm_cmpeq_ps(v, zero);
      return _mm_div_ps(one, _mm_or_ps(_mm_and_ps(isZero, tiny), _mm_andnot_ps(isZero, v)));
    };
    auto slabAxis = [](__m128 lo, __m128 hi, __m128 inv, __m128& tNear, __m128& tFar) {
      const __m128 a = _mm_mul_ps(lo, inv), b = _mm_mul_ps(hi, inv);
      tNear = _mm_max_ps(tNear, _mm_min_ps(a, b));
      tFar = _mm_min_ps(tFar, _mm_max_ps(a, b));
    };
    for (; c + 3 <= p.c1; c += 4) {
      const __m128 xn = _mm_loadu_ps(&rays.xn[c]);
      const __m128 ix = inverse(_mm_add_ps(bx, _mm_mul_ps(xn, rx)));
      const __m128 iy = inverse(_mm_add_ps(by, _mm_mul_ps(xn, ry)));
      const __m128 iz = inverse(_mm_add_ps(bz, _mm_mul_ps(xn, rz)));
      __m128 tNear = _mm_set1_ps(-1e30f), tFar = _mm_set1_ps(1e30f);
      slabAxis(_mm_set1_ps(bounds.lo[0]), _mm_set1_ps(bounds.hi[0]), ix, tNear, tFar);
      slabAxis(_mm_set1_ps(bounds.lo[1]), _mm_set1_ps(bounds.hi[1]), iy, tNear, tFar);
      slabAxis(_mm_set1_ps(bounds.lo[2]), _mm_set1_ps(bounds.hi[2]), iz, tNear, tFar);
      const __m128 meets = _mm_and_ps(_mm_and_ps(_mm_cmple_ps(tNear, tFar), _mm_cmpgt_ps(tFar, zero)),
                                      _mm_cmplt_ps(tNear, _mm_loadu_ps(zrow + c)));
      int lanes = _mm_movemask_ps(meets);
      if (lanes == 0) continue;
      alignas(16) float inv[3][4];
      _mm_store_ps(inv[0], ix);
      _mm_store_ps(inv[1], iy);
      _mm_store_ps(inv[2], iz);
      while (lanes) {
        const int k = __builtin_ctz(unsigned(lanes));
        lanes &= lanes - 1;
        intersectPixel(p, base + rays.xn[c + k] * p.right, inv[0][k], inv[1][k], inv[2][k], zrow[c + k], srow[c + k]);
      }
    }
#endif
    for (; c <= p.c1; ++c) {
      const Vec3f d = base + rays.xn[c] * p.right;
      const float ix = 1.f / nonZero(d.x), iy = 1.f / nonZero(d.y), iz = 1.f / nonZero(d.z);
      float tNear, tFar;
      slab(bounds.lo, bounds.hi, ix, iy, iz, tNear, tFar);
      if (tNear <= tFar && tFar > 0 && tNear < zrow[c]) intersectPixel(p, d, ix, iy, iz, zrow[c], srow[c]);
    }
  }
}

void RayCaster::intersectPixel(const PreparedSolid& p, const Vec3f& d, float ix, float iy, float iz, float& depth,
                               std::uint32_t& surface) const {
  const Solid& solid = *p.solid;
  float best = depth;
  std::uint32_t bestSurface = surface;
  if (solid.cylinder) {
    // Side: |o_xy + t d_xy| = radius, the nearer root, between the floor and the top.
    const float r2 = solid.radius * solid.radius;
    const float c = p.origin.x * p.origin.x + p.origin.y * p.origin.y - r2;
    const float a = d.x * d.x + d.y * d.y;
    const float b = p.origin.x * d.x + p.origin.y * d.y;
    if (c > 0 && a > 0) {
      const float disc = b * b - a * c;
      if (disc >= 0) {
        const float t = (-b - std::sqrt(disc)) / a;
        const float z = p.origin.z + t * d.z;
        if (t > kMinHitDepth && t < best && z >= 0 && z <= solid.height) {
          best = t;
          bestSurface = solid.firstSurface;
        }
      }
    }
    // Top: the disc at the cylinder's height, seen from above.
    if (p.origin.z > solid.height && d.z < 0) {
      const float t = (solid.height - p.origin.z) * iz;
      const float x = p.origin.x + t * d.x, y = p.origin.y + t * d.y;
      if (x * x + y * y <= r2 && t > kMinHitDepth && t < best) {
        best = t;
        bestSurface = solid.firstSurface + 1;
      }
    }
  } else {
    // The parts four at a time: for a table's nine boxes three four-wide slab tests, cheaper than
    // bounding groups of them.
    const Slabs4* four = &slabs4_[p.firstSlab4];
    for (int chunk = 0; chunk < p.chunks; ++chunk) {
      int lane;
      const float t = nearestEntry(four[chunk], ix, iy, iz, best, lane);
      if (t < best) {
        best = t;
        const Slabs4& b = four[chunk];
        const float lo[3] = {b.lo[0][lane], b.lo[1][lane], b.lo[2][lane]};
        const float hi[3] = {b.hi[0][lane], b.hi[1][lane], b.hi[2][lane]};
        bestSurface = solid.firstSurface + 6u * std::uint32_t(4 * chunk + lane) + entryFace(lo, hi, ix, iy, iz);
      }
    }
  }
  depth = best;
  surface = bestSurface;
}

}  // namespace lightnav::render::detail
