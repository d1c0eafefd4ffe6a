#include "lightnav/rig/run_recorder.h"

#include <cmath>
#include <cstdio>

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/random.h"
#include "lightnav/render/camera_model.h"
#include "lightnav/render/mrpt_observation.h"
#include "lightnav/render/rawlog_writer.h"
#include "lightnav/render/recording_start.h"

namespace lightnav::rig {
namespace {

// The odometry stream's random draws: a stream of the scenario seed of its own.
constexpr std::uint64_t kOdometryStream = 0x0d0;

}  // namespace

std::string tumPoseLine(double t, const render::Pose3& sensorInWorld) {
  const auto axes = render::opticalAxes(sensorInWorld);
  const Quaternion q = quaternionFromColumns(axes.right, axes.down, axes.forward);
  char buf[200];
  std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", t, sensorInWorld.x, sensorInWorld.y,
                sensorInWorld.z, q.x, q.y, q.z, q.w);
  return buf;
}

struct RunRecorder::Impl {
  Impl(const world::Scenario& s, const std::string& d, const RecordingOptions& o)
      : dir(d), options(o), rng(Random(s.seed).split(kOdometryStream)), start(s.car.start), odometry(s.car.start) {
    makeDirectories(dir);
    writer = std::make_unique<render::RawlogWriter>(joinPath(dir, "run.rawlog"));
  }
  std::string dir;
  RecordingOptions options;
  Random rng;
  Pose2 start;     // the known start the tracker of a run without an atlas starts from
  Pose2 odometry;  // integrated from the noisy commanded velocities, starting at the true start
  std::unique_ptr<render::RawlogWriter> writer;
  std::string groundTruth = "# ground truth of the camera (optical frame) in the world: timestamp tx ty tz qx qy qz qw\n";
  std::size_t frames = 0;
};

RunRecorder::RunRecorder(const world::Scenario& scenario, const std::string& dir, const RecordingOptions& options)
    : impl_(std::make_unique<Impl>(scenario, dir, options)) {}

RunRecorder::~RunRecorder() = default;

void RunRecorder::onPhysicsStep(const sim::Simulator& sim, double dt, const render::RgbdFrame* frame) {
  Impl& im = *impl_;
  // Odometry: the commanded velocities as wheel encoders would report them, with noise.
  const double v = sim.commandedSpeed() * (1.0 + im.rng.normal(0.0, im.options.odometry_speed_noise));
  const double w = sim.commandedTurnRate() + im.rng.normal(0.0, im.options.odometry_turn_noise);
  im.odometry.x += v * std::cos(im.odometry.theta) * dt;
  im.odometry.y += v * std::sin(im.odometry.theta) * dt;
  im.odometry.theta = wrapToPi(im.odometry.theta + w * dt);
  if (!frame) return;
  const double t = frame->timestamp;
  if (im.frames == 0)
    im.writer->writeComment(t, render::formatRecordingStart({im.start, frame->sensor_on_car}), render::kRecordingStartLabel);
  im.writer->writeFrame(*frame);
  im.writer->writeOdometry(t, im.odometry, v, w);
  im.writer->writeGroundTruth(t, frame->car_pose);
  // Stamped like the rawlog (UNIX time kSimulationEpoch + t), so both files line up.
  im.groundTruth += tumPoseLine(render::kSimulationEpoch + t, frame->sensor_in_world);
  ++im.frames;
}

void RunRecorder::finish() {
  impl_->writer->close();
  writeFileAtomically(joinPath(impl_->dir, "groundtruth.txt"), impl_->groundTruth);
}

std::size_t RunRecorder::frames() const { return impl_->frames; }

}  // namespace lightnav::rig
