#include "lightnav/world/faults.h"

#include "lightnav/common/text.h"

namespace lightnav::world {
namespace {

// "T0 T1" with 0 <= T0 < T1 (s).
TimeWindow readWindow(ConfigSection& sec, const std::string& key, const TimeWindow& def) {
  const auto w = sec.numbers(key, {def.begin, def.end}, 2, 2, "T0 T1 in seconds, 0 <= T0 < T1", NumberRule::atLeast(0));
  if (w[1] <= w[0])
    sec.fail(key, formatNumber(w[0]) + " " + formatNumber(w[1]) + " is empty (expected T0 < T1 seconds)");
  return {w[0], w[1]};
}

}  // namespace

bool FaultSpec::changesFrames() const {
  return depth_hole_fraction > 0 || blur_length_px > 1 || light_gain != 1 || light_offset != 0;
}

FaultSpec FaultSpec::load(const Config& config) {
  ConfigSection sec = config.section("faults");
  FaultSpec f;
  f.drop_probability = sec.number("drop_probability", f.drop_probability, NumberRule::between(0, 1));
  if (sec.has("drop_window")) f.drop_window = readWindow(sec, "drop_window", {});
  f.depth_hole_fraction = sec.number("depth_hole_fraction", f.depth_hole_fraction, NumberRule::between(0, 0.9));
  f.depth_hole_radius_px = sec.number("depth_hole_radius_px", f.depth_hole_radius_px, NumberRule::between(1, 1000));
  f.depth_holes_from = sec.number("depth_holes_from", f.depth_holes_from, NumberRule::atLeast(0));
  f.blur_length_px = int(sec.integer("blur_length_px", f.blur_length_px, 0, 201));
  // Absent: always (a window with no end, which no INI number spells).
  if (sec.has("blur_window")) f.blur_window = readWindow(sec, "blur_window", f.blur_window);
  f.light_gain = sec.number("light_gain", f.light_gain, NumberRule::between(0, 10));
  f.light_offset = sec.number("light_offset", f.light_offset, NumberRule::between(-255, 255));
  f.light_from = sec.number("light_from", f.light_from, NumberRule::atLeast(0));
  if (sec.has("kidnap_time")) f.kidnap_time = sec.requiredNumber("kidnap_time", NumberRule::atLeast(0));
  if (f.kidnap_time) {
    const auto p = sec.requiredNumbers("kidnap_pose", 3, 3, "x y yaw_deg, where the car is moved at kidnap_time");
    f.kidnap_pose = {p[0], p[1], wrapToPi(deg2rad(p[2]))};
  } else if (sec.has("kidnap_pose")) {
    sec.fail("kidnap_pose", "set without kidnap_time (expected kidnap_time = T seconds as well)");
  }
  f.map_shift = sec.number("map_shift", f.map_shift, NumberRule::between(0, 5));
  f.map_drop = int(sec.integer("map_drop", f.map_drop, 0, 1000));
  f.pose_offset = sec.number("pose_offset", f.pose_offset, NumberRule::between(0, 5));
  sec.rejectUnreadKeys();
  return f;
}

}  // namespace lightnav::world
