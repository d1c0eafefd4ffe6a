// Mapping costs on the paper room (docs/mapping.md): fusing one 640x480 RGB-D frame into the grid
// (own band-aware ray casting at pixel strides 2 and 4, MRPT's scan insertion), taking the grid out of
// the builder (MRPT cells to the value type, enclosed holes filled), inflating it into the costmap,
// extracting the obstacles, saving the three grid files.
//   bench_mapping --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "lightnav/common/atomic_file.h"
#include "lightnav/mapping/grid_files.h"
#include "lightnav/mapping/mapping_options.h"
#include "lightnav/render/renderer.h"
#include "lightnav/world/scenario_loader.h"
#include "mapping_test_support.h"

namespace {

using namespace lightnav;
using namespace lightnav::mapping;

struct Drive {
  world::Scenario scenario;
  std::vector<render::RgbdFrame> frames;  // every 0.5 m of the tests' route
  MapExtent extent, room;
  OccupancyGrid grid;  // from all of them
};

const Drive& drive() {
  static const Drive d = [] {
    Drive d;
    d.scenario = world::loadScenario(mapping::test::paperRoomPath());
    const world::Room& r = d.scenario.room;
    d.room = {r.minX(), r.maxX(), r.minY(), r.maxY()};
    d.extent = {r.minX() - 0.25, r.maxX() + 0.25, r.minY() - 0.25, r.maxY() + 0.25};
    render::Renderer renderer(d.scenario, render::RenderOptions::fromConfig(d.scenario.config));
    const std::vector<Pose2> poses = mapping::test::routePoses(mapping::test::paperRoomRoute(), 0.5, deg2rad(45));
    GridBuilder builder(d.extent, GridBuilderOptions());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      d.frames.push_back(renderer.render(poses[i], i / 30.0, i));
      builder.insert(d.frames.back(), d.frames.back().sensor_in_world);
    }
    d.grid = builder.grid();
    return d;
  }();
  return d;
}

void insertFrames(benchmark::State& state, const GridBuilderOptions& options) {
  const Drive& d = drive();
  GridBuilder builder(d.extent, options);
  std::size_t i = 0;
  for (auto _ : state) {
    const render::RgbdFrame& f = d.frames[i++ % d.frames.size()];
    builder.insert(f, f.sensor_in_world);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_InsertFrame(benchmark::State& state) {
  GridBuilderOptions o;
  o.pixel_stride = int(state.range(0));
  insertFrames(state, o);
}
BENCHMARK(BM_InsertFrame)->Arg(4)->Arg(2)->Unit(benchmark::kMillisecond);

void BM_InsertFrameMrptScan(benchmark::State& state) {
  GridBuilderOptions o;
  o.ray_casting = GridBuilderOptions::RayCasting::MrptScan;
  insertFrames(state, o);
}
BENCHMARK(BM_InsertFrameMrptScan)->Unit(benchmark::kMillisecond);

void BM_GridFromBuilder(benchmark::State& state) {
  const Drive& d = drive();
  GridBuilder builder(d.extent, GridBuilderOptions());
  for (const render::RgbdFrame& f : d.frames) builder.insert(f, f.sensor_in_world);
  for (auto _ : state) benchmark::DoNotOptimize(builder.grid());
}
BENCHMARK(BM_GridFromBuilder)->Unit(benchmark::kMillisecond);

void BM_Inflate(benchmark::State& state) {
  const Drive& d = drive();
  for (auto _ : state) benchmark::DoNotOptimize(inflate(d.grid, CostmapOptions()));
}
BENCHMARK(BM_Inflate)->Unit(benchmark::kMillisecond);

void BM_ExtractObstacles(benchmark::State& state) {
  const Drive& d = drive();
  for (auto _ : state) benchmark::DoNotOptimize(extractObstacles(d.grid, ObstacleExtractionOptions(), d.room));
}
BENCHMARK(BM_ExtractObstacles)->Unit(benchmark::kMillisecond);

void BM_SaveGrid(benchmark::State& state) {
  const Drive& d = drive();
  const std::string dir = "/tmp/lightnav_bench_mapping";
  for (auto _ : state) saveGrid(dir, d.grid);
  removeTree(dir);
}
BENCHMARK(BM_SaveGrid)->Unit(benchmark::kMillisecond);

}  // namespace
