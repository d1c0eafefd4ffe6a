#include "lightnav/render/rawlog_writer.h"

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CObservation3DRangeScan.h>
#include <mrpt/obs/CObservationComment.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CObservationRobotPose.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/serialization/CArchive.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "gz_stream.h"
#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"

namespace lightnav::render {

struct RawlogWriter::Impl {
  std::string path, temporaryPath;
  detail::GzFileStream file;
  std::size_t count = 0;
  bool open = false;
  double epoch = kSimulationEpoch;  // UNIX time of simulated time 0

  // Drops the temporary file: no partial rawlog is ever left under either name.
  void discard() {
    if (!open) return;
    file.close();
    std::remove(temporaryPath.c_str());
    open = false;
  }
};

RawlogWriter::RawlogWriter(const std::string& path, int compressionLevel, double epoch) : impl_(std::make_unique<Impl>()) {
  impl_->path = path;
  impl_->epoch = epoch;
  impl_->temporaryPath = temporaryPathFor(path);
  if (compressionLevel < 0 || compressionLevel > 9)
    throw Error(path + ": gzip compression level " + std::to_string(compressionLevel) + " (expected 0 to 9)");
  if (!impl_->file.open(impl_->temporaryPath, detail::GzFileStream::Mode::Write, compressionLevel))
    throw Error(path + ": cannot create rawlog: " + std::strerror(errno));
  impl_->open = true;
}

RawlogWriter::~RawlogWriter() {
  if (impl_) impl_->discard();
}
RawlogWriter::RawlogWriter(RawlogWriter&&) noexcept = default;
RawlogWriter& RawlogWriter::operator=(RawlogWriter&& other) noexcept {
  if (this != &other) {
    if (impl_) impl_->discard();
    impl_ = std::move(other.impl_);
  }
  return *this;
}

void RawlogWriter::write(const mrpt::obs::CObservation& observation) {
  if (!impl_ || !impl_->open) throw std::logic_error("RawlogWriter::write after close");
  try {
    auto archive = mrpt::serialization::archiveFrom(impl_->file);
    archive << observation;
  } catch (const std::exception&) {
    impl_->discard();
    throw Error(impl_->path + ": cannot write rawlog (disk full or file system error)");
  }
  ++impl_->count;
}

void RawlogWriter::writeFrame(const RgbdFrame& frame, const std::string& sensorLabel, double maxRange) {
  mrpt::obs::CObservation3DRangeScan obs;
  toObservation(frame, obs, sensorLabel, maxRange, impl_->epoch);
  write(obs);
}

void RawlogWriter::writeOdometry(double timestamp, const Pose2& odometry, double v, double omega,
                                 const std::string& sensorLabel) {
  mrpt::obs::CObservationOdometry obs;
  obs.sensorLabel = sensorLabel;
  obs.timestamp = mrpt::Clock::fromDouble(impl_->epoch + timestamp);
  obs.odometry = mrpt::poses::CPose2D(odometry.x, odometry.y, odometry.theta);
  obs.hasVelocities = true;
  obs.velocityLocal = mrpt::math::TTwist2D(v, 0, omega);
  write(obs);
}

void RawlogWriter::writeGroundTruth(double timestamp, const Pose2& truePose, const std::string& sensorLabel) {
  mrpt::obs::CObservationRobotPose obs;
  obs.sensorLabel = sensorLabel;
  obs.timestamp = mrpt::Clock::fromDouble(impl_->epoch + timestamp);
  obs.pose.mean = mrpt::poses::CPose3D(truePose.x, truePose.y, 0, truePose.theta, 0, 0);
  obs.pose.cov.setZero();
  write(obs);
}

void RawlogWriter::writeComment(double timestamp, const std::string& text, const std::string& sensorLabel) {
  mrpt::obs::CObservationComment obs;
  obs.sensorLabel = sensorLabel;
  obs.timestamp = mrpt::Clock::fromDouble(impl_->epoch + timestamp);
  obs.text = text;
  write(obs);
}

void RawlogWriter::close() {
  if (!impl_ || !impl_->open) throw std::logic_error("RawlogWriter::close called twice");
  const bool ok = impl_->file.close();
  impl_->open = false;
  if (!ok) {
    std::remove(impl_->temporaryPath.c_str());
    throw Error(impl_->path + ": cannot write rawlog (disk full or file system error while closing)");
  }
  commitTemporaryFile(impl_->temporaryPath, impl_->path);
}

const std::string& RawlogWriter::path() const { return impl_->path; }
std::size_t RawlogWriter::observationCount() const { return impl_->count; }

}  // namespace lightnav::render
