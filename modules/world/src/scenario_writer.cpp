#include "lightnav/world/scenario_writer.h"

#include <cstdio>

namespace lightnav::world {
namespace {

// 17 significant digits: a double printed this way reads back to the same bits.
std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

std::string scenarioToIni(const Scenario& s, const std::string& header_comment) {
  std::string o;
  if (!header_comment.empty()) o += "; " + header_comment + "\n";
  o += "[scenario]\nname = " + s.name + "\nseed = " + std::to_string(s.seed) + "\n\n";
  o += "[room]\nsize = " + num(s.room.size_x) + " " + num(s.room.size_y) + "\nwall_height = " + num(s.room.wall_height) + "\n\n";
  o += "[car]\nlength = " + num(s.car.length) + "\nwidth = " + num(s.car.width) + "\nsafe_radius = " + num(s.car.safe_radius) +
       "\nv_max = " + num(s.car.v_max) + "\nomega_max = " + num(s.car.omega_max) + "\nstart = " + num(s.car.start.x) + " " +
       num(s.car.start.y) + " " + num(rad2deg(s.car.start.theta)) + "\n\n";
  const auto& c = s.camera;
  o += "[camera]\nwidth = " + std::to_string(c.width) + "\nheight = " + std::to_string(c.height) + "\nhfov_deg = " + num(rad2deg(c.hfov)) +
       "\nrate_hz = " + num(c.rate_hz) + "\nmount = " + num(c.mount_x) + " " + num(c.mount_y) + " " + num(c.mount_z) + " " +
       num(rad2deg(c.mount_pitch)) + "\n\n";
  for (const auto& ob : s.obstacles) {
    o += "[obstacle." + ob.name + "]\nshape = " + toString(ob.shape) + "\n";
    const bool walker = ob.walk_radius > 0;  // its path is drawn again from the seed on loading
    if (ob.path.empty() || walker) o += "center = " + num(ob.center.x) + " " + num(ob.center.y) + "\n";
    o += "size = " + num(ob.length) + " " + num(ob.width) + " " + num(ob.height) + "\nyaw_deg = " + num(rad2deg(ob.yaw)) + "\n";
    o += std::string("mapped = ") + (ob.mapped ? "true" : "false") + "\n";
    if (walker) {
      o += "walk = " + num(ob.walk_radius) + "\nspeed = " + num(ob.speed) + "\n";
    } else if (!ob.path.empty()) {
      o += "path =";
      for (const auto& p : ob.path) o += " " + num(p.x) + " " + num(p.y);
      o += "\nspeed = " + num(ob.speed) + "\n";
    }
    o += "\n";
  }
  for (const auto& t : s.targets) {
    o += "[target." + t.name + "]\npose = " + num(t.position.x) + " " + num(t.position.y);
    if (t.yaw) o += " " + num(rad2deg(*t.yaw));
    o += "\n\n";
  }
  const auto& r = s.run;
  o += "[run]\nlocalization = " + r.localization + "\nplanner = " + r.planner + "\nlocal_planner = " + r.local_planner +
       "\nmax_time = " + num(r.max_time) + "\ncontrol_rate_hz = " + num(r.control_rate_hz) + "\nphysics_rate_hz = " +
       num(r.physics_rate_hz) + "\ngoal_tolerance = " + num(r.goal_tolerance) + "\ngoal_yaw_tolerance_deg = " +
       num(rad2deg(r.goal_yaw_tolerance)) + "\nstop_on_collision = " + (r.stop_on_collision ? "true" : "false") +
       "\ndeadlock_time = " + num(r.deadlock_time) + "\ntracking_latency = " + num(r.tracking_latency) +
       "\nthreads = " + std::to_string(r.threads) + "\n";
  if (!r.target.empty()) o += "target = " + r.target + "\n";
  // Every other section ([planner.cbf], [render], [vslam], [teb], [mapping], [faults], ...) as it was
  // given: the model above owns only these, so a section added to the format is never dropped here.
  const auto writtenAbove = [](const std::string& sec) {
    static const char* const kModel[] = {"scenario", "room", "car", "camera", "run"};  // [faults] is copied
    for (const char* m : kModel)
      if (sec == m) return true;
    return sec.rfind("obstacle.", 0) == 0 || sec.rfind("target.", 0) == 0;
  };
  for (const auto& sec : s.config.sections()) {
    if (writtenAbove(sec)) continue;
    o += "\n[" + sec + "]\n";
    for (const auto& k : s.config.keys(sec)) o += k + " = " + s.config.value(sec, k) + "\n";
  }
  return o;
}

}  // namespace lightnav::world
