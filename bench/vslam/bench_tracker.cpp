// Tracker throughput on real Kinect frames (TUM fr1_rpy, first 120 frames, 640x480, 1000 ORB
// features): the whole tracker per frame, everything included (ORB over the grid, grid matching,
// LK + RANSAC epipolar culling, motion-only BA twice, local map, keyframes, local BA), one thread.
// Target: >= 60 frames/s. BM_TrackerFr1Rpy120FromFiles reads and decodes each frame's
// PNGs in the timed loop (what `lightnav track --tum` did on one thread); the others decode before
// timing. BM_TrackFr1Rpy120Pipeline{1Thread,2Threads} are `lightnav track --tum` per frame on the
// frame pipeline (reading, decoding and ORB on the second thread while a frame is tracked): their
// ratio, from one run, is the pipeline's speed-up on the host.
//   taskset -c 0 bench_vslam --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true
//     --benchmark_report_aggregates_only=true
// (interleaved, so a slow spell of a shared host does not fall on one benchmark only). The
// pipeline's two-thread row needs two cores: `taskset -c 0,1` for it.
// Skips (with a message) when ../shared/data is absent.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <sys/stat.h>

#include "lightnav/vslam/features.h"
#include "lightnav/vslam/frame_pipeline.h"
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

// Where the timed loop takes its frames from: decoded beforehand, or read and decoded from the files.
enum class Frames { Decoded, FromFiles };

void trackSequence(benchmark::State& state, bool culling, Frames source) {
  if (!haveData()) {
    state.SkipWithError(("TUM data not found at " + kDir).c_str());
    return;
  }
  cv::setNumThreads(1);
  const auto& decoded = frames();
  const TumSequence seq = TumSequence::open(kDir);
  const RgbdCamera camera = tumCamera("fr1");
  TrackerOptions o;
  o.epipolar_culling = culling;
  int lost = 0;
  RgbdInput loaded;  // as `lightnav track --tum`: one frame whose buffers each load reuses
  for (auto _ : state) {
    Tracker t(camera, o, 1);
    lost = 0;
    for (std::size_t i = 0; i < seq.size(); ++i) {
      if (source == Frames::FromFiles) seq.loadInto(i, camera, loaded);
      lost += t.track(source == Frames::Decoded ? decoded[i] : loaded).state != TrackingState::Ok;
    }
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(seq.size()));  // items_per_second = frames/s
  state.counters["lost"] = lost;
}

void BM_TrackerFr1Rpy120(benchmark::State& s) { trackSequence(s, true, Frames::Decoded); }
void BM_TrackerFr1Rpy120NoCulling(benchmark::State& s) { trackSequence(s, false, Frames::Decoded); }
void BM_TrackerFr1Rpy120FromFiles(benchmark::State& s) { trackSequence(s, true, Frames::FromFiles); }
BENCHMARK(BM_TrackerFr1Rpy120)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrackerFr1Rpy120NoCulling)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrackerFr1Rpy120FromFiles)->Unit(benchmark::kMillisecond)->UseRealTime();

// Everything included, as `lightnav track --tum --threads N`: the frames read, decoded and their
// features extracted on the frame pipeline (N - 1 threads ahead of the tracker; 1: all on this one).
void pipelineSequence(benchmark::State& state, int threads) {
  if (!haveData()) {
    state.SkipWithError(("TUM data not found at " + kDir).c_str());
    return;
  }
  cv::setNumThreads(1);
  const TumSequence seq = TumSequence::open(kDir);
  const RgbdCamera camera = tumCamera("fr1");
  const TrackerOptions o;
  int lost = 0;
  for (auto _ : state) {
    Tracker t(camera, o, 1);
    lost = 0;
    FramePipeline frames([&] { return tumFrameSource(seq, seq.size(), t.camera(), t.options().extractor); }, threads);
    while (const PreparedFrame* f = frames.next()) lost += t.track(*f).state != TrackingState::Ok;
  }
  state.SetItemsProcessed(state.iterations() * std::int64_t(seq.size()));  // items_per_second = frames/s
  state.counters["lost"] = lost;
}

void BM_TrackFr1Rpy120Pipeline1Thread(benchmark::State& s) { pipelineSequence(s, 1); }
void BM_TrackFr1Rpy120Pipeline2Threads(benchmark::State& s) { pipelineSequence(s, 2); }
void BM_TrackFr1Rpy120Pipeline3Threads(benchmark::State& s) { pipelineSequence(s, 3); }
BENCHMARK(BM_TrackFr1Rpy120Pipeline1Thread)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrackFr1Rpy120Pipeline2Threads)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TrackFr1Rpy120Pipeline3Threads)->Unit(benchmark::kMillisecond)->UseRealTime();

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

// Reading and decoding one frame's two PNGs: with TumSequence::load, or through OpenCV (libpng +
// zlib) as load() decoded them before its own PNG path (modules/vslam/src/png_decoder.h), the
// reference for the first one's ratio.
enum class Decoder { TumSequenceLoad, OpenCv };

void decodeFrames(benchmark::State& state, Decoder decoder) {
  if (!haveData()) {
    state.SkipWithError("TUM data not found");
    return;
  }
  cv::setNumThreads(1);
  const TumSequence seq = TumSequence::open(kDir);
  const RgbdCamera camera = tumCamera("fr1");
  std::size_t i = 0;
  RgbdInput loaded;
  for (auto _ : state) {
    const std::size_t k = i++ % seq.size();
    if (decoder == Decoder::TumSequenceLoad) {
      seq.loadInto(k, camera, loaded);
      benchmark::DoNotOptimize(loaded.gray.data());
    } else {
      benchmark::DoNotOptimize(cv::imread(seq.frames()[k].rgb_path, cv::IMREAD_GRAYSCALE));
      benchmark::DoNotOptimize(cv::imread(seq.frames()[k].depth_path, cv::IMREAD_UNCHANGED));
    }
  }
}

void BM_DecodeTumFrame(benchmark::State& s) { decodeFrames(s, Decoder::TumSequenceLoad); }
void BM_DecodeTumFrameOpenCv(benchmark::State& s) { decodeFrames(s, Decoder::OpenCv); }
BENCHMARK(BM_DecodeTumFrame)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DecodeTumFrameOpenCv)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
