// The frame pipeline (frame_pipeline.h): frames come out in order, whatever the number of threads;
// the end of the input ends it; an error a source throws for a frame reaches the caller after every
// frame before it, as it would on one thread.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "lightnav/common/error.h"
#include "lightnav/vslam/frame_pipeline.h"

using namespace lightnav;
using namespace lightnav::vslam;

namespace {

struct Counts {
  std::atomic<int> sources{0};  // sources made (one per worker)
  std::atomic<int> calls{0};    // frames asked for
};

// Frame i of `count` carries i as its timestamp; frame `failAt` throws.
std::function<FrameSource()> countingSources(std::size_t count, std::size_t failAt, Counts& counts) {
  return [=, &counts] {
    ++counts.sources;
    return [=, &counts](std::size_t i, PreparedFrame& f) {
      ++counts.calls;
      if (i >= count) return false;
      if (i == failAt) throw Error("frame " + std::to_string(i) + ": damaged");
      f.input.timestamp = double(i);
      return true;
    };
  };
}

// The timestamps of the frames next() returns until the end or an error (its message in `error`).
std::vector<double> drain(FramePipeline& p, std::string& error) {
  std::vector<double> out;
  try {
    while (const PreparedFrame* f = p.next()) out.push_back(f->input.timestamp);
  } catch (const Error& e) {
    error = e.what();
  }
  return out;
}

std::vector<double> firstIndices(std::size_t n) {
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) v.push_back(double(i));
  return v;
}

}  // namespace

TEST(FramePipeline, FramesComeInOrderOnAnyNumberOfThreads) {
  for (int threads : {1, 2, 3, 5}) {
    Counts counts;
    FramePipeline p(countingSources(23, std::size_t(-1), counts), threads);
    EXPECT_EQ(counts.sources.load(), std::max(1, threads - 1)) << threads << " threads";
    std::string error;
    EXPECT_EQ(drain(p, error), firstIndices(23)) << threads << " threads";
    EXPECT_EQ(error, "");
    EXPECT_EQ(p.next(), nullptr);  // stays at the end
  }
}

TEST(FramePipeline, AnErrorComesAfterTheFramesBeforeIt) {
  for (int threads : {1, 2, 3}) {
    Counts counts;
    FramePipeline p(countingSources(40, 7, counts), threads);
    std::string error;
    EXPECT_EQ(drain(p, error), firstIndices(7)) << threads << " threads";
    EXPECT_EQ(error, "frame 7: damaged") << threads << " threads";
    EXPECT_EQ(p.next(), nullptr);
  }
}

// Two slots per worker: a worker is at most two of its frames ahead of the caller, and a pipeline
// given up early stops its workers (no hang).
TEST(FramePipeline, WorkersStayTwoFramesAheadAndStopWhenDestroyed) {
  Counts counts;
  {
    FramePipeline p(countingSources(1000, std::size_t(-1), counts), 3);
    ASSERT_NE(p.next(), nullptr);
    ASSERT_NE(p.next(), nullptr);
  }
  // Frame 0 taken and freed, frame 1 held: worker 0 (even frames) may have prepared 0, 2 and 4 (in
  // frame 0's slot), worker 1 (odd frames) 1 and 3; frames 5 and 6 need slots still taken.
  EXPECT_GE(counts.calls.load(), 2);
  EXPECT_LE(counts.calls.load(), 5);
}
