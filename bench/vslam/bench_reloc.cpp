// Relocalisation in the paper-room atlas (docs/tracker.md "Atlas and relocalisation",
// docs/PERFORMANCE.md): the atlas of the mapping drive (tests/vslam/paper_room_atlas.h) refined by
// the full BA, then one relocalisation per query from random free poses (frames rendered before
// timing). BM_Relocalize: the time of Tracker::track on the query frame of a fresh relocalising
// tracker (ORB extraction, retrieval, matching, RANSAC, BA); the tracker's construction (copying
// the atlas, building the vocabulary) is outside the timing. Counters: success rate and the
// share within 5 cm and 2 degrees. The atlas is built on first use (a few minutes) and cached in
// $LIGHTNAV_ATLAS_CACHE (default build dir/bench_atlas; a `lightnav map` output directory works too:
// its atlas.bin is read). The quality pass also runs each query with the bounded turn search of
// `run --atlas` (a view every degree, at most a full turn: `run` turns at 0.5 rad/s and sees a frame
// every 0.95 degrees) and reports that success rate.
//   taskset -c 0 bench_reloc --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sys/stat.h>

#include "paper_room_atlas.h"

namespace {

// The turn search's step between views (deg): `run`'s (0.5 rad/s at 30 frames/s: 0.95 degrees).
constexpr double kTurnStepDeg = 1.0;

using namespace lightnav;
using namespace lightnav::vslam;

struct Data {
  world::Scenario scenario = paper_room::scenario();
  render::Renderer renderer{scenario, render::RenderOptions{}};
  Atlas atlas;
  std::vector<RgbdInput> queries;
  std::vector<Eigen::Isometry3d> truth;
  Data() {
    const char* env = std::getenv("LIGHTNAV_ATLAS_CACHE");
    const std::string dir = env ? env : std::string(LIGHTNAV_BINARY_DIR) + "/bench_atlas";
    struct stat st {};
    if (::stat((dir + "/atlas.bin").c_str(), &st) == 0) {
      atlas = Atlas::load(dir);
    } else {
      paper_room::MappingRun run = paper_room::mapRoom(renderer, paper_room::mappingRoute(), 1, true);
      atlas = run.atlas;
      const GlobalBaReport r = atlas.globalBundleAdjustment();
      std::fprintf(stderr, "mapping: %d frames, %d lost, %zu keyframes, %zu points; full BA %.0f ms\n", run.frames, run.lost,
                   atlas.keyframeCount(), atlas.pointCount(), r.ms);
      atlas.save(dir);
    }
    render::RgbdFrame f;
    const auto poses = paper_room::randomFreePoses(scenario, 100, 7);
    for (std::size_t i = 0; i < poses.size(); ++i) {
      renderer.renderFromPose(poses[i], 0, 100000 + i, f);
      queries.push_back(inputFromFrame(f));
      truth.push_back(opticalPoseInWorld(poses[i]));
    }
    // Quality pass (untimed): success rate and error distribution, one line per miss to stderr.
    const RgbdCamera cam = cameraFor(renderer.intrinsics());
    std::vector<double> ep, ea, ms;
    int ok = 0, good = 0;
    for (std::size_t q = 0; q < queries.size(); ++q) {
      Tracker t(cam, TrackerOptions(), atlas, 1);
      const FrameResult r = t.track(queries[q]);
      ms.push_back(r.ms);
      if (!r.relocalized) {
        std::fprintf(stderr, "query %zu (%.2f %.2f %.0f deg): not relocalised (%s, %d features, %d candidates)\n", q, poses[q].x,
                     poses[q].y, poses[q].yaw * 180 / kPi, r.reason.c_str(), r.features, r.reloc_candidates);
        continue;
      }
      ++ok;
      const paper_room::PoseError err = paper_room::poseError(r.T_wc, truth[q]);
      ep.push_back(err.m), ea.push_back(err.deg);
      good += err.within(0.05, 2.0);
      if (!err.within(0.05, 2.0))
        std::fprintf(stderr, "query %zu (%.2f %.2f %.0f deg): error %.3f m %.2f deg, %d inliers\n", q, poses[q].x, poses[q].y,
                     poses[q].yaw * 180 / kPi, err.m, err.deg, r.inliers);
    }
    const auto quantile = [](std::vector<double> v, double p) {
      if (v.empty()) return 0.0;
      std::sort(v.begin(), v.end());
      return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
    };
    // With the bounded turn search of `run --atlas` (a view every degree, at most a full turn).
    int turnOk = 0, turnGood = 0;
    std::vector<double> turned;
    for (std::size_t q = 0; q < poses.size(); ++q) {
      Tracker t(cam, TrackerOptions(), atlas, 1);
      render::Pose3 at;
      double deg = 0;
      const FrameResult r = paper_room::relocalizeTurning(t, renderer, poses[q], kTurnStepDeg, 200000 + 1000 * q, at, deg);
      if (!r.relocalized) continue;
      const paper_room::PoseError err = paper_room::poseError(r.T_wc, opticalPoseInWorld(at));
      ++turnOk, turnGood += err.within(0.05, 2.0), turned.push_back(deg);
      if (!err.within(0.2, 3.0))
        std::fprintf(stderr, "query %zu turned %.0f deg: wrong pose, error %.3f m %.2f deg, %d inliers\n", q, deg, err.m, err.deg,
                     r.inliers);
    }
    std::fprintf(stderr, "with the turn search: relocalised %d/%zu, within 5 cm and 2 deg %d; median turn %.0f deg\n", turnOk,
                 poses.size(), turnGood, quantile(turned, 0.5));
    std::fprintf(stderr,
                 "relocalised %d/%zu, within 5 cm and 2 deg %d; position error median %.1f mm, 90%% %.1f mm, max %.1f mm; "
                 "angle median %.2f deg, 90%% %.2f, max %.2f; track() median %.1f ms, max %.1f ms\n",
                 ok, queries.size(), good, 1e3 * quantile(ep, 0.5), 1e3 * quantile(ep, 0.9), 1e3 * quantile(ep, 1.0),
                 quantile(ea, 0.5), quantile(ea, 0.9), quantile(ea, 1.0), quantile(ms, 0.5), quantile(ms, 1.0));
  }
};

Data& data() {
  static Data d;
  return d;
}

void BM_Relocalize(benchmark::State& state) {
  cv::setNumThreads(1);
  Data& d = data();
  const RgbdCamera cam = cameraFor(d.renderer.intrinsics());
  std::size_t i = 0;
  int tried = 0, ok = 0, good = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Tracker t(cam, TrackerOptions(), d.atlas, 1);
    const std::size_t q = i++ % d.queries.size();
    state.ResumeTiming();
    const FrameResult r = t.track(d.queries[q]);
    state.PauseTiming();
    ++tried;
    if (r.relocalized) {
      ++ok;
      good += paper_room::poseError(r.T_wc, d.truth[q]).within(0.05, 2.0);
    }
    state.ResumeTiming();
  }
  state.counters["relocalized"] = double(ok) / double(std::max(tried, 1));
  state.counters["within_5cm_2deg"] = double(good) / double(std::max(tried, 1));
}
BENCHMARK(BM_Relocalize)->Unit(benchmark::kMillisecond)->Iterations(100);

}  // namespace
