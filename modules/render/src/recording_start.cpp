#include "lightnav/render/recording_start.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "lightnav/common/error.h"

namespace lightnav::render {
namespace {

constexpr const char* kPrefix = "lightnav start";

}  // namespace

std::string formatRecordingStart(const RecordingStart& s) {
  char buf[400];
  std::snprintf(buf, sizeof buf, "%s car %.17g %.17g %.17g sensor %.17g %.17g %.17g %.17g %.17g %.17g", kPrefix,
                s.car_start.x, s.car_start.y, s.car_start.theta, s.sensor_on_car.x, s.sensor_on_car.y,
                s.sensor_on_car.z, s.sensor_on_car.yaw, s.sensor_on_car.pitch, s.sensor_on_car.roll);
  return buf;
}

std::optional<RecordingStart> parseRecordingStart(const std::string& text, const std::string& context) {
  if (text.rfind(kPrefix, 0) != 0) return std::nullopt;
  std::istringstream in(text.substr(std::string(kPrefix).size()));
  std::string car, sensor, rest;
  RecordingStart s;
  Pose3& m = s.sensor_on_car;
  // strtod-exact: operator>> on double reads the %.17g digits back to the same value.
  in >> car >> s.car_start.x >> s.car_start.y >> s.car_start.theta >> sensor >> m.x >> m.y >> m.z >> m.yaw >> m.pitch >> m.roll;
  const bool finite = std::isfinite(s.car_start.x) && std::isfinite(s.car_start.y) && std::isfinite(s.car_start.theta) &&
                      std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.z) && std::isfinite(m.yaw) &&
                      std::isfinite(m.pitch) && std::isfinite(m.roll);
  if (!in || car != "car" || sensor != "sensor" || (in >> rest) || !finite)
    throw Error(context + ": malformed start comment '" + text.substr(0, 120) +
                "' (expected 'lightnav start car X Y THETA sensor X Y Z YAW PITCH ROLL')");
  return s;
}

}  // namespace lightnav::render
