#include "lightnav/render/renderer.h"

#include <stdexcept>
#include <string>

#include "lightnav/common/random.h"
#include "lightnav/common/text.h"
#include "lightnav/render/camera_model.h"
#include "ray_caster.h"
#include "scene.h"
#include "sensor_model.h"
#include "surface_shading.h"
#include "view.h"

namespace lightnav::render {

namespace {
constexpr std::uint64_t kNoiseStream = 0x4e4f495345ULL;  // "NOISE": the frames' sensor noise
}  // namespace

struct Renderer::Impl {
  detail::Scene scene;
  PinholeIntrinsics intrinsics;
  Pose3 sensorOnCar;
  RenderOptions options;
  detail::PixelRays rays;
  Random noise;  // frame f draws from noise.split(f)
  detail::RayCaster caster;
  detail::SurfaceShader shader;
  detail::SensorModel sensor;
  std::vector<float> depth;               // true z-depth (m) per pixel
  std::vector<std::uint32_t> surface;     // surface id per pixel
  std::vector<std::uint32_t> rgbRow;      // shaded colour of one row, packed

  Impl(const world::Scenario& s, const RenderOptions& o)
      : scene(detail::buildScene(s)),
        intrinsics(intrinsicsFor(s.camera)),
        sensorOnCar(render::sensorPoseOnCar(s.camera)),
        options(o),
        rays(intrinsics),
        noise(Random(s.seed).split(kNoiseStream)),
        sensor(o, intrinsics.width),
        depth(std::size_t(intrinsics.width) * intrinsics.height),
        surface(depth.size()),
        rgbRow(std::size_t(intrinsics.width)) {}

  void renderView(const Pose3& pose, double t, std::uint64_t frameIndex, RgbdFrame& out) {
    const world::Room& room = scene.room;
    if (!(pose.x > room.minX() && pose.x < room.maxX() && pose.y > room.minY() && pose.y < room.maxY() &&
          pose.z > 0 && pose.z < room.wall_height))
      throw std::invalid_argument("Renderer: camera at (" + formatNumber(pose.x) + ", " + formatNumber(pose.y) + ", " +
                                  formatNumber(pose.z) + ") is not inside the room");
    const detail::View view = detail::viewFor(pose);
    caster.prepare(scene, rays, view, t);
    shader.prepare(scene, view, t);

    const int W = intrinsics.width, H = intrinsics.height;
    out.intrinsics = intrinsics;
    out.timestamp = t;
    out.index = frameIndex;
    out.sensor_in_world = pose;
    out.rgb.resize(std::size_t(W) * H * 3);
    out.depth_mm.resize(std::size_t(W) * H);
    // Row by row, so each row's buffers are used while they are in cache; the depth of row r - 1
    // follows the cast of row r (its edge test needs the rows above and below). Row r draws depth
    // noise from stream r and image noise from stream H + r.
    const Random frameNoise = noise.split(frameIndex);
    auto depthRow = [&](int r) {
      sensor.depthRow(r, depth.data(), H, frameNoise.split(std::uint64_t(r)), &out.depth_mm[std::size_t(r) * W]);
    };
    for (int r = 0; r < H; ++r) {
      const std::size_t row = std::size_t(r) * W;
      caster.castRow(r, rays, view, &depth[row], &surface[row]);
      shader.shadeRow(r, rays, view, &depth[row], &surface[row], rgbRow.data());
      sensor.colourRow(rgbRow.data(), frameNoise.split(std::uint64_t(H + r)), &out.rgb[3 * row]);
      if (r > 0) depthRow(r - 1);
    }
    depthRow(H - 1);
  }
};

Renderer::Renderer(const world::Scenario& scenario, const RenderOptions& options)
    : impl_(std::make_unique<Impl>(scenario, options)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const PinholeIntrinsics& Renderer::intrinsics() const { return impl_->intrinsics; }
const Pose3& Renderer::sensorOnCar() const { return impl_->sensorOnCar; }
const RenderOptions& Renderer::options() const { return impl_->options; }

void Renderer::render(const Pose2& carPose, double t, std::uint64_t frameIndex, RgbdFrame& out) {
  impl_->renderView(composeOnCar(carPose, impl_->sensorOnCar), t, frameIndex, out);
  out.car_pose = carPose;
  out.sensor_on_car = impl_->sensorOnCar;
}

RgbdFrame Renderer::render(const Pose2& carPose, double t, std::uint64_t frameIndex) {
  RgbdFrame f;
  render(carPose, t, frameIndex, f);
  return f;
}

void Renderer::renderFromPose(const Pose3& sensorInWorld, double t, std::uint64_t frameIndex, RgbdFrame& out) {
  impl_->renderView(sensorInWorld, t, frameIndex, out);
  // A car at the camera's planar projection with the camera straight above it: the two compose to
  // the camera pose, as for a rendered car.
  out.car_pose = {sensorInWorld.x, sensorInWorld.y, sensorInWorld.yaw};
  out.sensor_on_car = Pose3{0, 0, sensorInWorld.z, 0, sensorInWorld.pitch, sensorInWorld.roll};
}

}  // namespace lightnav::render
