#pragma once
// Writes an MRPT rawlog (observations-only format, gzip-compressed, readable by rawlog-edit and
// RawLogViewer): RGB-D frames as CObservation3DRangeScan, odometry as CObservationOdometry, ground
// truth as CObservationRobotPose, or any other observation. The file is written to a temporary name
// and renamed onto its path by close(); if close() is never reached (an error, an exception) the
// temporary file is removed and no partial rawlog is left behind. Timestamps (s) are simulated
// time, stored as the UNIX time epoch + t (kSimulationEpoch by default, see mrpt_observation.h).
#include <cstddef>
#include <memory>
#include <string>

#include "lightnav/common/geometry.h"
#include "lightnav/render/mrpt_observation.h"
#include "lightnav/render/rgbd_frame.h"

namespace mrpt::obs {
class CObservation;
}

namespace lightnav::render {

inline const char* const kDefaultOdometrySensorLabel = "ODOMETRY";
inline const char* const kDefaultGroundTruthSensorLabel = "GROUND_TRUTH";

class RawlogWriter {
 public:
  // compressionLevel: gzip level 0..9 (1: fastest). Throws lightnav::Error if the file cannot be created.
  explicit RawlogWriter(const std::string& path, int compressionLevel = 1, double epoch = kSimulationEpoch);
  ~RawlogWriter();
  RawlogWriter(RawlogWriter&&) noexcept;
  RawlogWriter& operator=(RawlogWriter&&) noexcept;

  // Appends any observation. Throws lightnav::Error naming the path if writing fails (disk full).
  void write(const mrpt::obs::CObservation& observation);
  // Appends a frame as a CObservation3DRangeScan (see mrpt_observation.h).
  void writeFrame(const RgbdFrame& frame, const std::string& sensorLabel = kDefaultRgbdSensorLabel,
                  double maxRange = 10.0);
  // Appends a CObservationOdometry: the cumulative odometry pose (m, m, rad) and the local
  // velocities v (m/s, forward) and omega (rad/s), at `timestamp` (s).
  void writeOdometry(double timestamp, const Pose2& odometry, double v, double omega,
                     const std::string& sensorLabel = kDefaultOdometrySensorLabel);
  // Appends a CObservationRobotPose with the true pose of the car (zero covariance).
  void writeGroundTruth(double timestamp, const Pose2& truePose,
                        const std::string& sensorLabel = kDefaultGroundTruthSensorLabel);
  // Appends a CObservationComment holding `text` (e.g. recording_start.h's line).
  void writeComment(double timestamp, const std::string& text, const std::string& sensorLabel);

  // Flushes, closes and renames the temporary file onto path(). Throws lightnav::Error on failure.
  void close();

  const std::string& path() const;
  std::size_t observationCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::render
