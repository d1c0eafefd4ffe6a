#include "lightnav/vslam/frame_pipeline.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "lightnav/common/stopwatch.h"
#include "lightnav/vslam/tum_reader.h"

namespace lightnav::vslam {
namespace {

// One frame's place between a worker and the caller. A worker fills a Free slot without the lock
// (nobody else touches a Free slot) and then publishes it; the caller frees it on its next call.
struct Slot {
  enum class State { Free, Ready, End, Failed };
  State state = State::Free;
  PreparedFrame frame;
  std::exception_ptr error;
};

struct Worker {
  FrameSource source;
  Slot slots[2];  // the worker's j-th frame goes to slot j % 2
  std::thread thread;
};

}  // namespace

FrameSource tumFrameSource(const TumSequence& seq, std::size_t count, const RgbdCamera& camera, const ExtractorOptions& options) {
  auto extractor = std::make_shared<const FeatureExtractor>(camera, options);
  return [&seq, count, camera, extractor](std::size_t i, PreparedFrame& f) {
    if (i >= count) return false;
    const auto t0 = std::chrono::steady_clock::now();
    seq.loadInto(i, camera, f.input);
    f.load_ms = msSince(t0);
    prepareFeatures(*extractor, f);
    return true;
  };
}

struct FramePipeline::Impl {
  // threads <= 1: the caller's own source and frame.
  FrameSource inlineSource;
  PreparedFrame inlineFrame;

  std::vector<Worker> workers;
  std::mutex mutex;
  std::condition_variable changed;  // a slot's state or `stop` changed
  bool stop = false;

  std::size_t nextIndex = 0;  // the frame next() returns next
  Slot* held = nullptr;       // the slot of the frame the caller has
  bool finished = false;      // the end (or an error) was returned

  void run(Worker& w, std::size_t first);
  Slot& slotOf(std::size_t i) {
    const std::size_t n = workers.size();
    return workers[i % n].slots[(i / n) % 2];
  }
};

// Worker w prepares frames first, first + n, first + 2n, ... until the end, an error or a stop.
void FramePipeline::Impl::run(Worker& w, std::size_t first) {
  const std::size_t n = workers.size();
  for (std::size_t j = 0;; ++j) {
    Slot& s = w.slots[j % 2];
    {
      std::unique_lock<std::mutex> lock(mutex);
      changed.wait(lock, [&] { return stop || s.state == Slot::State::Free; });
      if (stop) return;
    }
    Slot::State result;
    try {
      result = w.source(first + j * n, s.frame) ? Slot::State::Ready : Slot::State::End;
    } catch (...) {
      s.error = std::current_exception();
      result = Slot::State::Failed;
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      s.state = result;
    }
    changed.notify_all();
    if (result != Slot::State::Ready) return;
  }
}

FramePipeline::FramePipeline(const std::function<FrameSource()>& makeSource, int threads) : impl_(std::make_unique<Impl>()) {
  Impl& im = *impl_;
  if (threads <= 1) {
    im.inlineSource = makeSource();
    return;
  }
  im.workers.resize(std::size_t(threads - 1));
  for (Worker& w : im.workers) w.source = makeSource();
  try {
    for (std::size_t k = 0; k < im.workers.size(); ++k)
      im.workers[k].thread = std::thread([&im, k] { im.run(im.workers[k], k); });
  } catch (...) {
    // A thread that could not start: stop (and join) the ones that did.
    {
      std::lock_guard<std::mutex> lock(im.mutex);
      im.stop = true;
    }
    im.changed.notify_all();
    for (Worker& w : im.workers)
      if (w.thread.joinable()) w.thread.join();
    throw;
  }
}

FramePipeline::~FramePipeline() {
  Impl& im = *impl_;
  {
    std::lock_guard<std::mutex> lock(im.mutex);
    im.stop = true;
  }
  im.changed.notify_all();
  for (Worker& w : im.workers)
    if (w.thread.joinable()) w.thread.join();
}

const PreparedFrame* FramePipeline::next() {
  Impl& im = *impl_;
  if (im.finished) return nullptr;
  if (im.workers.empty()) {
    try {
      if (im.inlineSource(im.nextIndex, im.inlineFrame)) return ++im.nextIndex, &im.inlineFrame;
    } catch (...) {
      im.finished = true;
      throw;
    }
    im.finished = true;
    return nullptr;
  }
  Slot& s = im.slotOf(im.nextIndex);
  Slot::State state;
  {
    std::unique_lock<std::mutex> lock(im.mutex);
    if (im.held) im.held->state = Slot::State::Free;  // its worker may fill it with a later frame
    im.held = nullptr;
    im.changed.notify_all();
    im.changed.wait(lock, [&] { return s.state != Slot::State::Free; });
    state = s.state;
  }
  // Published: the worker leaves this slot alone until it is freed.
  if (state == Slot::State::Failed) {
    im.finished = true;
    std::rethrow_exception(s.error);
  }
  if (state == Slot::State::End) {
    im.finished = true;
    return nullptr;
  }
  im.held = &s;
  ++im.nextIndex;
  return &s.frame;
}

}  // namespace lightnav::vslam
