#pragma once
// The known start of a recorded run, as a text comment at the head of its rawlog
// (CObservationComment, label "LIGHTNAV_START"): the car's start pose and the camera's pose on the
// car, each number printed to round-trip exactly (%.17g). `lightnav run` starts its tracker at
// composeOnCar(start, sensor_on_car); `lightnav track --rawlog --known-start` reads the comment and
// starts at the same pose, to the bit, so the recorded run's tracker trajectory is reproduced exactly.
// (The rawlog's ground-truth poses cannot serve: MRPT's CPose3D does not round-trip yaw/pitch/roll
// exactly through serialisation.)
#include <optional>
#include <string>

#include "lightnav/common/geometry.h"
#include "lightnav/render/rgbd_frame.h"

namespace lightnav::render {

inline const char* const kRecordingStartLabel = "LIGHTNAV_START";

struct RecordingStart {
  Pose2 car_start;     // the pose the car (and its tracker) started from (m, rad)
  Pose3 sensor_on_car; // the camera on the car (MRPT sensor convention)
};

// "lightnav start car X Y THETA sensor X Y Z YAW PITCH ROLL"
std::string formatRecordingStart(const RecordingStart& start);
// nullopt if `text` is not such a line (another comment); throws lightnav::Error naming `context`
// if it starts like one but is malformed.
std::optional<RecordingStart> parseRecordingStart(const std::string& text, const std::string& context);

}  // namespace lightnav::render
