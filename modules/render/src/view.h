#pragma once
// The camera of one frame as the per-pixel loops need it: pixel ray directions in the optical frame
// (fixed per camera) and the frame's camera position and axes in the world (float, for speed).
//
// The ray of pixel (c, r) is d = forward + xn[c] * right + yn[r] * down (world). Its camera-z component
// is 1, so a hit at o + t d has z-depth exactly t: the caster's t is the depth image.
#include <vector>

#include "lightnav/render/camera_model.h"

namespace lightnav::render::detail {

struct PixelRays {
  int width = 0, height = 0;
  std::vector<float> xn;  // (c - cx) / fx per column
  std::vector<float> yn;  // (r - cy) / fy per row
  double fx = 1, fy = 1, cx = 0, cy = 0;
  explicit PixelRays(const PinholeIntrinsics& k)
      : width(k.width), height(k.height), xn(k.width), yn(k.height), fx(k.fx), fy(k.fy), cx(k.cx), cy(k.cy) {
    for (int c = 0; c < k.width; ++c) xn[c] = float((c - k.cx) / k.fx);
    for (int r = 0; r < k.height; ++r) yn[r] = float((r - k.cy) / k.fy);
  }
  PixelRays() = default;
};

struct Vec3f {
  float x = 0, y = 0, z = 0;
};
inline Vec3f operator+(Vec3f a, Vec3f b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3f operator-(Vec3f a, Vec3f b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3f operator*(float s, Vec3f a) { return {s * a.x, s * a.y, s * a.z}; }
inline float dot(Vec3f a, Vec3f b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

struct View {
  Vec3f origin, right, down, forward;  // world frame
  // The ray of row r before adding its column's share: forward + yn[r] * down.
  Vec3f rowBase(float yn) const { return forward + yn * down; }
};

inline View viewFor(const Pose3& sensorInWorld) {
  const OpticalAxes a = opticalAxes(sensorInWorld);
  auto f = [](const std::array<double, 3>& v) { return Vec3f{float(v[0]), float(v[1]), float(v[2])}; };
  View v;
  v.origin = {float(sensorInWorld.x), float(sensorInWorld.y), float(sensorInWorld.z)};
  v.right = f(a.right);
  v.down = f(a.down);
  v.forward = f(a.forward);
  return v;
}

}  // namespace lightnav::render::detail
