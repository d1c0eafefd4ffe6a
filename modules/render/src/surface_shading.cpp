#include "surface_shading.h"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lightnav::render::detail {
namespace {

// One light from above and to the side; faces turned away from it get the ambient part only.
constexpr float kAmbient = 0.65f, kDiffuse = 0.35f;  // at most 1: the sampler's shade is <= 256
const Vec3f kToLight = {0.4f / 1.0124f, 0.25f / 1.0124f, 0.88f / 1.0124f};  // unit vector

// Lambert factor as a fraction of 256 (the texture sampler's fixed-point scale).
std::uint32_t lambert(Vec3f n) {
  const float f = kAmbient + kDiffuse * std::max(0.f, dot(n, kToLight));
  return std::min(256u, std::uint32_t(256.f * f + 0.5f));
}

Vec3f rotateZ(Vec3f v, float c, float s) { return {c * v.x - s * v.y, s * v.x + c * v.y, v.z}; }

}  // namespace

void SurfaceShader::prepare(const Scene& scene, const View& view, double t) {
  surfaces_.assign(scene.surfaceCount, Surface{});
  const world::Room& room = scene.room;
  const float minX = float(room.minX()), maxX = float(room.maxX());
  const float minY = float(room.minY()), maxY = float(room.maxY()), H = float(room.wall_height);

  // A plane surface whose texture axes (unit, world) start at `origin`.
  auto plane = [&](std::uint32_t id, const Material& m, Vec3f uAxis, Vec3f vAxis, Vec3f origin, Vec3f normal) {
    Surface& s = surfaces_[id];
    s.material = &m;
    s.au = m.texelsPerMetreU * uAxis;
    s.av = m.texelsPerMetreV * vAxis;
    s.u0 = -dot(origin, s.au);
    s.v0 = -dot(origin, s.av);
    s.normal = normal;
    s.shade = lambert(normal);
    s.texelsPerMetre = std::max(m.texelsPerMetreU, m.texelsPerMetreV);
  };
  const auto& mat = [&](RoomFace f) -> const Material& { return scene.materials[scene.roomMaterial[f]]; };
  // Room faces: texture u runs to the right of a viewer facing the face, v down from the top.
  plane(kFloor, mat(kFloor), {1, 0, 0}, {0, -1, 0}, {minX, maxY, 0}, {0, 0, 1});
  plane(kCeiling, mat(kCeiling), {1, 0, 0}, {0, -1, 0}, {minX, maxY, H}, {0, 0, -1});
  plane(kWestWall, mat(kWestWall), {0, 1, 0}, {0, 0, -1}, {minX, minY, H}, {1, 0, 0});
  plane(kEastWall, mat(kEastWall), {0, -1, 0}, {0, 0, -1}, {maxX, maxY, H}, {-1, 0, 0});
  plane(kSouthWall, mat(kSouthWall), {-1, 0, 0}, {0, 0, -1}, {maxX, minY, H}, {0, 1, 0});
  plane(kNorthWall, mat(kNorthWall), {1, 0, 0}, {0, 0, -1}, {minX, maxY, H}, {0, -1, 0});

  // Box faces in the solid's frame, in face order -x, +x, -y, +y, -z, +z: outward normal, texture u
  // (to the right of a viewer facing the face; x on horizontal faces) and v (down; -y on top).
  static const Vec3f kNormal[6] = {{-1, 0, 0}, {1, 0, 0}, {0, -1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}};
  static const Vec3f kU[6] = {{0, -1, 0}, {0, 1, 0}, {1, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {1, 0, 0}};
  static const Vec3f kV[6] = {{0, 0, -1}, {0, 0, -1}, {0, 0, -1}, {0, 0, -1}, {0, 1, 0}, {0, -1, 0}};
  for (const Solid& solid : scene.solids) {
    const Vec2 centre = solid.obstacle.centerAt(t);
    const float c = float(std::cos(solid.obstacle.yaw)), s = float(std::sin(solid.obstacle.yaw));
    const Vec3f origin = {float(centre.x), float(centre.y), 0};
    if (solid.cylinder) {
      Surface& side = surfaces_[solid.firstSurface];
      side.material = &scene.materials[solid.sideMaterial];
      side.cylinderSide = true;
      side.axisX = origin.x, side.axisY = origin.y;
      side.radius = solid.radius, side.height = solid.height;
      side.texelsPerMetre = std::max(side.material->texelsPerMetreU, side.material->texelsPerMetreV);
      plane(solid.firstSurface + 1, scene.materials[solid.capMaterial], rotateZ({1, 0, 0}, c, s),
            rotateZ({0, -1, 0}, c, s), origin, {0, 0, 1});
      continue;
    }
    for (std::size_t p = 0; p < solid.parts.size(); ++p) {
      const Material& m = scene.materials[solid.partMaterial[p]];
      for (int f = 0; f < 6; ++f)
        plane(solid.firstSurface + std::uint32_t(6 * p + f), m, rotateZ(kU[f], c, s), rotateZ(kV[f], c, s), origin,
              rotateZ(kNormal[f], c, s));
    }
  }
  for (auto& s : surfaces_) {
    s.uAtCamera = dot(view.origin, s.au) + s.u0;
    s.vAtCamera = dot(view.origin, s.av) + s.v0;
  }
}

void SurfaceShader::shadeRow(int r, const PixelRays& rays, const View& view, const float* depthRow,
                             const std::uint32_t* surfaceRow, std::uint32_t* __restrict rgbRow) const {
  RowFrame row;
  row.base = view.rowBase(rays.yn[r]);
  row.length2 = 1.f + rays.yn[r] * rays.yn[r];
  row.invFx = float(1.0 / rays.fx);
  const int W = rays.width;
  for (int c = 0; c < W;) {
    const std::uint32_t id = surfaceRow[c];
    const Surface& s = surfaces_[id];
    if (s.cylinderSide) {
      rgbRow[c] = shadeCylinderPixel(s, row, view, rays.xn[c], depthRow[c]);
      ++c;
      continue;
    }
    int end = c + 1;
    while (end < W && surfaceRow[end] == id) ++end;
    shadePlaneRun(s, row, view, rays.xn.data(), depthRow, c, end, rgbRow);
    c = end;
  }
}

void SurfaceShader::shadePlaneRun(const Surface& s, const RowFrame& row, const View& view, const float* xnRow,
                                  const float* depthRow, int c0, int c1, std::uint32_t* __restrict rgbRow) const {
  // Along a row d = base + xn * right, so d.a = base.a + xn (right.a) for any vector a: over a run
  // of pixels on one plane the texture coordinates and the slant are affine in xn and t.
  const float uBase = dot(row.base, s.au), uStep = dot(view.right, s.au);
  const float vBase = dot(row.base, s.av), vStep = dot(view.right, s.av);
  const float nBase = dot(row.base, s.normal), nStep = dot(view.right, s.normal);
  const float footprintScale = s.texelsPerMetre * row.invFx;
  const Texture& texture = s.material->texture;
  // Pixel footprint on the surface in texels, squared: the geometric mean of its two axes,
  // t/(fx |d|) across the ray and t/(fx |n.d|) along the slant, with |d| ~ (1 + |d|^2)/2 (within 4%
  // over a 90 deg field of view; the mip level only changes at factors of 2).
  int c = c0;
#if defined(__SSE2__)
  // Four pixels at a time for the coordinates and levels; the samples themselves one by one.
  const __m128 uB = _mm_set1_ps(uBase), uS = _mm_set1_ps(uStep), uC = _mm_set1_ps(s.uAtCamera);
  const __m128 vB = _mm_set1_ps(vBase), vS = _mm_set1_ps(vStep), vC = _mm_set1_ps(s.vAtCamera);
  const __m128 nB = _mm_set1_ps(nBase), nS = _mm_set1_ps(nStep), fS = _mm_set1_ps(footprintScale);
  const __m128 len2 = _mm_set1_ps(row.length2), half = _mm_set1_ps(0.5f), fixed = _mm_set1_ps(128.f);
  const __m128 absMask = _mm_castsi128_ps(_mm_set1_epi32(0x7fffffff)), minSlant = _mm_set1_ps(1e-6f);
  const __m128 one = _mm_set1_ps(1.f), sixteen = _mm_set1_ps(16.f), minFootprint2 = _mm_set1_ps(1.f / 4096.f);
  const __m128i plain = _mm_set1_epi32(16);
  const __m128i maxLevel = _mm_set1_epi32(texture.maxLevel());
  alignas(16) std::int32_t u128[4], v128[4], level[4], sharpness[4];
  for (; c + 4 <= c1; c += 4) {
    const __m128 t = _mm_loadu_ps(depthRow + c), xn = _mm_loadu_ps(xnRow + c);
    const __m128 u = _mm_add_ps(uC, _mm_mul_ps(t, _mm_add_ps(uB, _mm_mul_ps(xn, uS))));
    const __m128 v = _mm_add_ps(vC, _mm_mul_ps(t, _mm_add_ps(vB, _mm_mul_ps(xn, vS))));
    const __m128 nd = _mm_max_ps(_mm_and_ps(_mm_add_ps(nB, _mm_mul_ps(xn, nS)), absMask), minSlant);
    const __m128 across = _mm_mul_ps(t, fS);
    const __m128 length = _mm_add_ps(half, _mm_mul_ps(half, _mm_add_ps(len2, _mm_mul_ps(xn, xn))));
    const __m128 footprint2 = _mm_div_ps(_mm_mul_ps(across, across), _mm_mul_ps(length, nd));
    // round(log2 f) = floor(log2(2 f^2) / 2) from the float exponent, at least 0 (as mipLevelForSquared).
    const __m128i exponent = _mm_sub_epi32(
        _mm_and_si128(_mm_srli_epi32(_mm_castps_si128(_mm_add_ps(footprint2, footprint2)), 23), _mm_set1_epi32(255)),
        _mm_set1_epi32(127));
    __m128i lv = _mm_srai_epi32(exponent, 1);
    lv = _mm_andnot_si128(_mm_srai_epi32(lv, 31), lv);  // at least 0
    const __m128i beyond = _mm_cmpgt_epi32(lv, maxLevel);  // at most the texture's last level
    _mm_store_si128(reinterpret_cast<__m128i*>(level), _mm_or_si128(_mm_and_si128(beyond, maxLevel), _mm_andnot_si128(beyond, lv)));
    // Sharpness: 16 / f when magnifying (f^2 < 1, floored at 1/4096), else 16 (as sharpness16ForSquared).
    const __m128 magnifying = _mm_cmplt_ps(footprint2, one);
    __m128i sharpness4 = plain;
    if (_mm_movemask_ps(magnifying) != 0) {
      const __m128 magnification = _mm_div_ps(one, _mm_sqrt_ps(_mm_max_ps(footprint2, minFootprint2)));
      sharpness4 = _mm_cvttps_epi32(
          _mm_or_ps(_mm_and_ps(magnifying, _mm_mul_ps(sixteen, magnification)), _mm_andnot_ps(magnifying, sixteen)));
    }
    const __m128i u4 = _mm_cvttps_epi32(_mm_mul_ps(u, fixed)), v4 = _mm_cvttps_epi32(_mm_mul_ps(v, fixed));
    if (level[0] == level[1] && level[0] == level[2] && level[0] == level[3]) {  // nearly always
      texture.sample4Level(u4, v4, level[0], sharpness4, s.shade, rgbRow + c);
      continue;
    }
    _mm_store_si128(reinterpret_cast<__m128i*>(sharpness), sharpness4);
    _mm_store_si128(reinterpret_cast<__m128i*>(u128), u4);
    _mm_store_si128(reinterpret_cast<__m128i*>(v128), v4);
    for (int k = 0; k < 4; ++k) rgbRow[c + k] = texture.sampleLevel(u128[k], v128[k], level[k], sharpness[k], s.shade);
  }
#endif
  for (; c < c1; ++c) {
    const float t = depthRow[c], xn = xnRow[c];
    const float u = s.uAtCamera + t * (uBase + xn * uStep);
    const float v = s.vAtCamera + t * (vBase + xn * vStep);
    const float nd = std::max(std::abs(nBase + xn * nStep), 1e-6f);
    const float across = t * footprintScale;
    const float length = 0.5f + 0.5f * (row.length2 + xn * xn);
    const float footprint2 = across * across / (length * nd);
    rgbRow[c] = texture.sampleShaded(int(u * 128.f), int(v * 128.f), mipLevelForSquared(footprint2),
                                     sharpness16ForSquared(footprint2), s.shade);
  }
}

std::uint32_t SurfaceShader::shadeCylinderPixel(const Surface& s, const RowFrame& row, const View& view, float xn,
                                                float t) const {
  const Vec3f d = row.base + xn * view.right;
  const Vec3f p = view.origin + t * d;
  const float px = p.x - s.axisX, py = p.y - s.axisY;
  const Vec3f n = {px / s.radius, py / s.radius, 0};
  // Columns wrap once around the circumference, starting at the solid's -x side.
  const float u = (std::atan2(py, px) + float(kPi)) * (float(s.material->texture.width()) / float(2 * kPi));
  const float v = (s.height - p.z) * s.material->texelsPerMetreV;
  const float nd = std::max(std::abs(dot(d, n)), 1e-6f);
  const float across = t * s.texelsPerMetre * row.invFx;
  const float footprint2 = across * across / ((0.5f + 0.5f * dot(d, d)) * nd);
  return s.material->texture.sampleShaded(int(u * 128.f), int(v * 128.f), mipLevelForSquared(footprint2),
                                          sharpness16ForSquared(footprint2), lambert(n));
}

}  // namespace lightnav::render::detail
