#include "lightnav/render/renderer.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "lightnav/common/random.h"
#include "lightnav/common/thread_count.h"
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

// What one thread needs of its own to render rows: the sensor model's row buffers and a row of
// shaded colour.
struct RowWorker {
  detail::SensorModel sensor;
  std::vector<std::uint32_t> rgbRow;
  RowWorker(const RenderOptions& o, int width) : sensor(o, width), rgbRow(std::size_t(width)) {}
};

struct Renderer::Impl {
  detail::Scene scene;
  PinholeIntrinsics intrinsics;
  Pose3 sensorOnCar;
  RenderOptions options;
  detail::PixelRays rays;
  Random noise;  // frame f draws from noise.split(f)
  detail::RayCaster caster;
  detail::SurfaceShader shader;
  std::vector<RowWorker> workers;         // one per thread
  std::vector<float> depth;               // true z-depth (m) per pixel
  std::vector<std::uint32_t> surface;     // surface id per pixel

  Impl(const world::Scenario& s, const RenderOptions& o)
      : scene(detail::buildScene(s)),
        intrinsics(intrinsicsFor(s.camera)),
        sensorOnCar(render::sensorPoseOnCar(s.camera)),
        options(o),
        rays(intrinsics),
        noise(Random(s.seed).split(kNoiseStream)),
        depth(std::size_t(intrinsics.width) * intrinsics.height),
        surface(depth.size()) {
    const int threads = threadsOrCores(o.threads);
    for (int i = 0; i < std::min(threads, intrinsics.height); ++i) workers.emplace_back(o, intrinsics.width);
  }

  struct Frame {  // what every row of one frame shares
    const detail::View& view;
    Random noise;
    RgbdFrame& out;
  };

  void depthRow(RowWorker& w, const Frame& f, int r) {
    const int W = intrinsics.width, H = intrinsics.height;
    w.sensor.depthRow(r, depth.data(), H, f.noise.split(std::uint64_t(r)), &f.out.depth_mm[std::size_t(r) * W]);
  }

  // Rows [r0, r1), one by one so each row's buffers are used while they are in cache: cast,
  // shade and colour row r, then the depth of row r - 1 (its edge test needs the rows above and
  // below). The depth of a band's first and last rows needs rows of the neighbouring bands: it is
  // left to the caller unless the band reaches the image border. Row r draws depth noise from
  // stream r and image noise from stream H + r, whichever thread renders it.
  void renderBand(RowWorker& w, const Frame& f, int r0, int r1) {
    const int W = intrinsics.width, H = intrinsics.height;
    for (int r = r0; r < r1; ++r) {
      const std::size_t row = std::size_t(r) * W;
      caster.castRow(r, rays, f.view, &depth[row], &surface[row]);
      shader.shadeRow(r, rays, f.view, &depth[row], &surface[row], w.rgbRow.data());
      w.sensor.colourRow(w.rgbRow.data(), f.noise.split(std::uint64_t(H + r)), &f.out.rgb[3 * row]);
      const int q = r - 1;  // its neighbours are cast: q + 1 = r, and q - 1 if q is not the band's first row
      if (q >= r0 && (q > r0 || q == 0)) depthRow(w, f, q);
    }
    const int last = r1 - 1;
    if (r1 == H && (last > r0 || last == 0)) depthRow(w, f, last);
  }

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
    const Frame frame{view, noise.split(frameIndex), out};

    // Bands of rows, one per worker; the calling thread renders the first.
    const int bands = int(workers.size());
    auto bandStart = [&](int b) { return b * H / bands; };
    std::vector<std::thread> threads;
    for (int b = 1; b < bands; ++b)
      threads.emplace_back([&, b] { renderBand(workers[std::size_t(b)], frame, bandStart(b), bandStart(b + 1)); });
    renderBand(workers[0], frame, bandStart(0), bandStart(1));
    for (auto& th : threads) th.join();
    // The rows along band boundaries, now that their neighbours exist.
    for (int b = 1; b < bands; ++b) {
      depthRow(workers[0], frame, bandStart(b) - 1);
      depthRow(workers[0], frame, bandStart(b));
    }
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
