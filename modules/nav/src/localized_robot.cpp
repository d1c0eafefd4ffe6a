#include "lightnav/nav/localized_robot.h"

#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

namespace lightnav::nav {

// A frame taken from the car, and once tracked its estimate (or the exception tracking it threw).
struct LocalizedRobot::Job {
  render::RgbdFrame frame;
  CameraPoseEstimate estimate;
  TrackingProgress progress;
  std::exception_ptr error;
  bool done = false;  // guarded by Worker::mutex when a worker runs
};

namespace {

// Tracks the job's frame and takes the localizer's counts right after it.
template <class Job>
void trackInto(VisualLocalizer& localizer, Job& job) {
  try {
    job.estimate = localizer.addFrame(job.frame);
    job.progress = {localizer.estimates().size(), localizer.lostFrames(), localizer.loopClosures()};
  } catch (...) {
    job.error = std::current_exception();
  }
}

}  // namespace

// One thread that tracks the submitted jobs in order. Only the caller touches `pending_` (a deque:
// the jobs' addresses stay put while it appends and pops); the worker gets each job's address through
// its own queue, and the caller pops a job only once the worker has marked it done.
struct LocalizedRobot::Worker {
  std::mutex mutex;
  std::condition_variable wake, tracked;
  std::deque<Job*> queue;  // submitted, not yet taken by the thread
  bool stopping = false;
  std::thread thread;

  explicit Worker(VisualLocalizer& localizer) {
    thread = std::thread([this, &localizer] {
      for (;;) {
        Job* job = nullptr;
        {
          std::unique_lock<std::mutex> lock(mutex);
          wake.wait(lock, [this] { return stopping || !queue.empty(); });
          if (stopping) return;
          job = queue.front();
          queue.pop_front();
        }
        // The caller reads the job's results only once it is done (under the mutex).
        trackInto(localizer, *job);
        {
          std::lock_guard<std::mutex> lock(mutex);
          job->done = true;
        }
        tracked.notify_all();
      }
    });
  }
  ~Worker() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stopping = true;
    }
    wake.notify_all();
    thread.join();
  }
  void submit(Job* job) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      queue.push_back(job);
    }
    wake.notify_one();
  }
  void waitFor(const Job& job) {
    std::unique_lock<std::mutex> lock(mutex);
    tracked.wait(lock, [&job] { return job.done; });
  }
};

LocalizedRobot::LocalizedRobot(RobotInterface& car, VisualLocalizer& localizer, const Pose2& start,
                               const LocalizedRobotOptions& options)
    : car_(car), localizer_(localizer), start_(start), options_(options) {
  if (options_.worker) worker_ = std::make_unique<Worker>(localizer_);
}

LocalizedRobot::~LocalizedRobot() = default;

void LocalizedRobot::catchUp(double cutoff) {
  while (!pending_.empty() && pending_.front().frame.timestamp <= cutoff) {
    Job& job = pending_.front();
    if (worker_) {
      worker_->waitFor(job);
    } else if (!job.done) {  // (a job the worker finished before it was stopped is not tracked twice)
      trackInto(localizer_, job);
      job.done = true;
    }
    if (job.error) {
      // The worker must not track on past a failure the caller reports: stop it first.
      worker_.reset();
      std::rethrow_exception(job.error);
    }
    if (observer_) observer_(job.frame, job.estimate);
    current_ = job.estimate;
    progress_ = job.progress;
    pending_.pop_front();
  }
}

void LocalizedRobot::finish() {
  catchUp(std::numeric_limits<double>::infinity());
  worker_.reset();
}

RobotState LocalizedRobot::state() {
  RobotState s = car_.state();
  while (car_.nextCameraFrame(frame_)) {
    pending_.emplace_back();
    std::swap(pending_.back().frame, frame_);
    if (worker_) worker_->submit(&pending_.back());
  }
  // A microsecond of slack: a frame captured exactly `latency` ago is in use now.
  catchUp(s.t - options_.latency + 1e-6);
  if (!current_) {
    s.pose = start_;
    return s;
  }
  const CameraPoseEstimate& e = *current_;
  // Dead-reckon from the frame's time to now with the measured speeds (unicycle, midpoint heading).
  const double dt = std::max(0.0, s.t - e.t);
  const double mid = e.car.theta + 0.5 * s.omega * dt;
  s.pose = {e.car.x + s.v * dt * std::cos(mid), e.car.y + s.v * dt * std::sin(mid),
            wrapToPi(e.car.theta + s.omega * dt)};
  s.pose_valid = e.ok && dt <= options_.max_estimate_age;
  return s;
}

}  // namespace lightnav::nav
