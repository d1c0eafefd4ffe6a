#pragma once
// The synthetic RGB-D camera: an analytic CPU ray caster over the world's 3D geometry (floor,
// ceiling and four walls with procedural decoration; tables with top, apron and legs; boxes;
// vertical cylinders; moving obstacles at their pose at time t) followed by the sensor model
// (range limits, depth noise growing with z^2, invalidation at depth discontinuities, millimetre
// quantisation, image noise). Technique and sensor model: docs/rendering.md.
//
// Determinism: decoration is drawn from the scenario seed; a frame's noise from (scenario seed,
// frame index). The same scenario, pose, time and index give byte-identical frames.
#include <cstdint>
#include <memory>

#include "lightnav/render/render_options.h"
#include "lightnav/render/rgbd_frame.h"
#include "lightnav/world/scenario.h"

namespace lightnav::render {

class Renderer {
 public:
  // Builds the scene (geometry, decoration textures) of `scenario` and the camera of its [camera].
  // Takes about 0.1 s for the paper room; keep one Renderer per scenario.
  Renderer(const world::Scenario& scenario, const RenderOptions& options);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  const PinholeIntrinsics& intrinsics() const;
  const Pose3& sensorOnCar() const;
  const RenderOptions& options() const;

  // The frame of the car's camera with the car at `carPose` (world), at simulated time `t` (s),
  // numbered `frameIndex` (seeds the noise). Reuses `out`'s buffers.
  void render(const Pose2& carPose, double t, std::uint64_t frameIndex, RgbdFrame& out);
  RgbdFrame render(const Pose2& carPose, double t, std::uint64_t frameIndex);

  // The same for a camera placed anywhere in the room (e.g. test viewpoints). `out.car_pose` is the
  // camera's planar projection (x, y, yaw) and `out.sensor_on_car` (0, 0, z, 0, pitch, roll), so they
  // compose to the camera pose. Throws std::invalid_argument if the camera is not inside the room.
  void renderFromPose(const Pose3& sensorInWorld, double t, std::uint64_t frameIndex, RgbdFrame& out);

  // Not thread-safe: a Renderer keeps per-frame scratch buffers. Use one Renderer per thread.

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::render
