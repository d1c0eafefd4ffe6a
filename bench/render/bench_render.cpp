// Renderer throughput: RGB-D frames per second at 640x480 on one core in the paper room, along a
// drive that snakes through the corridors between the tables (so tables are seen near and far),
// with the default sensor model (noise on). Target: >= 200 frames/s.
//   bench_render --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "lightnav/render/renderer.h"
#include "lightnav/world/scenario_loader.h"

namespace {

using namespace lightnav;

const world::Scenario& paperRoom() {
  static const world::Scenario s = world::loadScenario(LIGHTNAV_SOURCE_DIR "/scenarios/paper_room.ini");
  return s;
}

// Car poses every 0.25 m along a serpentine through the room's corridors (outer ring at +-4.2 m,
// corridors between table rows at y = -1.5 and 1.5), heading along the way.
std::vector<Pose2> drive() {
  const std::vector<Vec2> waypoints = {{-4.2, -4.2}, {4.2, -4.2}, {4.2, -1.5}, {-4.2, -1.5},
                                       {-4.2, 1.5},  {4.2, 1.5},  {4.2, 4.2},  {-4.2, 4.2}};
  std::vector<Pose2> poses;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Vec2 a = waypoints[i - 1], b = waypoints[i];
    const double heading = std::atan2(b.y - a.y, b.x - a.x);
    const int steps = int((b - a).norm() / 0.25);
    for (int k = 0; k < steps; ++k) {
      const Vec2 p = a + (b - a) * (double(k) / steps);
      poses.push_back({p.x, p.y, heading});
    }
  }
  return poses;
}

void renderDrive(benchmark::State& state, const render::RenderOptions& options) {
  render::Renderer renderer(paperRoom(), options);
  const std::vector<Pose2> poses = drive();
  render::RgbdFrame frame;
  std::uint64_t index = 0;
  for (auto _ : state) {
    renderer.render(poses[index % poses.size()], double(index) / 30.0, index, frame);
    benchmark::DoNotOptimize(frame.depth_mm.data());
    ++index;
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()));  // items/s = frames/s
  state.counters["poses"] = double(poses.size());
}

render::RenderOptions oneThread(render::RenderOptions o) {
  o.threads = 1;
  return o;
}

void BM_PaperRoom_640x480_Noise(benchmark::State& state) { renderDrive(state, oneThread(render::RenderOptions{})); }
BENCHMARK(BM_PaperRoom_640x480_Noise)->Unit(benchmark::kMillisecond)->MinTime(3.0);

void BM_PaperRoom_640x480_Exact(benchmark::State& state) { renderDrive(state, oneThread(render::RenderOptions::exact())); }
BENCHMARK(BM_PaperRoom_640x480_Exact)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Both cores of the development machine ([render] threads = 2; the default, 0, takes every hardware
// thread), for the record; the target above is for one core.
void BM_PaperRoom_640x480_Noise_2Threads(benchmark::State& state) {
  render::RenderOptions options;
  options.threads = 2;
  renderDrive(state, options);
}
BENCHMARK(BM_PaperRoom_640x480_Noise_2Threads)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();

// The scene build (geometry and decoration textures), paid once per Renderer.
void BM_PaperRoom_SceneBuild(benchmark::State& state) {
  for (auto _ : state) {
    render::Renderer renderer(paperRoom(), render::RenderOptions{});
    benchmark::DoNotOptimize(&renderer);
  }
}
BENCHMARK(BM_PaperRoom_SceneBuild)->Unit(benchmark::kMillisecond);

}  // namespace
