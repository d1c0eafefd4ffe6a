#pragma once
// Frames read, decoded and their features extracted (prepared_frame.h) on worker threads while the
// caller tracks the previous one. The caller and the workers meet per frame index, never by time:
// the frames come out in order and are the same, whatever the number of threads and their timing.
#include <cstddef>
#include <functional>
#include <memory>

#include "lightnav/vslam/prepared_frame.h"

namespace lightnav::vslam {

// Fills `frame` with frame i of the input (images, features, load_ms), reusing its buffers; false:
// there is no frame i (the end of the input). A source is used by one thread only.
using FrameSource = std::function<bool(std::size_t i, PreparedFrame& frame)>;

class TumSequence;

// Frames 0..count-1 of `seq` (kept by the caller, read-only here): read and decoded
// (TumSequence::loadInto, into the frame's reused buffers) and their features extracted by an
// extractor of the source's own, made from `camera` and `options`.
FrameSource tumFrameSource(const TumSequence& seq, std::size_t count, const RgbdCamera& camera, const ExtractorOptions& options);

class FramePipeline {
 public:
  // threads <= 1: next() prepares each frame on the calling thread; no thread is started.
  // threads = n >= 2: n - 1 workers prepare the frames ahead of the caller, frame i on worker
  // i % (n - 1), each into two slots of its own (the one the caller holds and the next one).
  // `makeSource` is called once per worker, here, so that no state is shared between workers (each
  // has its own FeatureExtractor, for one). A source that must read its frames in order (a stream)
  // needs threads <= 2.
  FramePipeline(const std::function<FrameSource()>& makeSource, int threads);
  ~FramePipeline();  // stops the workers (after the frame each is preparing) and joins them
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // The next frame, or nullptr at the end of the input; valid until the next call. An exception the
  // source threw for this frame is rethrown here, after every frame before it was returned.
  const PreparedFrame* next();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::vslam
