// Tracker throughput on real Kinect frames (TUM fr1_rpy, first 120 frames, 640x480, 1000 ORB
// features): the whole tracker per frame, everything included (ORB over the grid, grid matching,
// LK + RANSAC epipolar culling, motion-only BA twice, local map, keyframes, local BA), one thread.
// Target (DESIGN.md): >= 60 frames/s. Frames are decoded before timing; decoding is measured apart.
//   taskset -c 0 bench_vslam --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Skips (with a message) when ../shared/data is absent.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include <sys/stat.h>

#include "lightnav/vslam/features.h"
#include "lightnav/vslam/tracker.h"
#include "lightnav/vslam/tum_reader.h"

namespace {

using namespace lightnav::vslam;

const std::string kDir = std::string(LIGHTNAV_SHARED_DATA_DIR) + "/tum_fr1_rpy_head120";

bool haveData() {
  struct stat st {};
  return ::stat(kDir.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

const std::vector<RgbdInput>& frames() {
  static const std::vector<RgbdInput> f = [] {
    std::vector<RgbdInput> v;
    const TumSequence seq = TumSequence::open(kDir);
    for (std::size_t i = 0; i < seq.size(); ++i) v.push_back(seq.load(i, tumCamera("fr1")));
    return v;
  }();
  return f;
}

void trackSequence(benchmark::State& state, bool culling) {
  if (!haveData()) {
    state.SkipWithError(("TUM data not found at " + kDir).c_str());
    return;
  }
  cv::setNumThreads(1);
  const auto& f = frames();
  TrackerOptions o;
  o.epipolar_culling = culling;
  int lost = 0;
  for (auto _ : state) {
    Tracker t(tumCamera("fr1"), o, 1);
    lost = 0;
    for (const auto& in : f) lost += t.track(in).state != TrackingState::Ok;
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(f.size()));  // items_per_second = frames/s
  state.counters["lost"] = lost;
}

void BM_TrackerFr1Rpy120(benchmark::State& s) { trackSequence(s, true); }
void BM_TrackerFr1Rpy120NoCulling(benchmark::State& s) { trackSequence(s, false); }
BENCHMARK(BM_TrackerFr1Rpy120)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrackerFr1Rpy120NoCulling)->Unit(benchmark::kMillisecond)->UseRealTime();

// ORB over the grid alone (one frame).
void BM_FeatureExtraction(benchmark::State& state) {
  if (!haveData()) {
    state.SkipWithError("TUM data not found");
    return;
  }
  cv::setNumThreads(1);
  const FeatureExtractor ex(tumCamera("fr1"), ExtractorOptions{});
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(ex.extract(frames()[i++ % frames().size()]));
}
BENCHMARK(BM_FeatureExtraction)->Unit(benchmark::kMillisecond)->UseRealTime();

// Decoding one frame's two PNGs (not part of the tracker's figure above).
void BM_DecodeTumFrame(benchmark::State& state) {
  if (!haveData()) {
    state.SkipWithError("TUM data not found");
    return;
  }
  cv::setNumThreads(1);
  const TumSequence seq = TumSequence::open(kDir);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(seq.load(i++ % seq.size(), tumCamera("fr1")));
}
BENCHMARK(BM_DecodeTumFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
