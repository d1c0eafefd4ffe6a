#pragma once
// Shared by test_atlas.cpp and bench/vslam/bench_reloc.cpp: the paper room's mapping drive (frames
// rendered at true poses, tracked from the known first pose), the atlas it gives, and random free
// query poses. Public headers only.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <string>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/common/random.h"
#include "lightnav/render/renderer.h"
#include "lightnav/vslam/atlas.h"
#include "lightnav/vslam/render_frames.h"
#include "lightnav/vslam/tracker.h"
#include "lightnav/world/scenario_loader.h"

namespace paper_room {

using namespace lightnav;

inline world::Scenario scenario() { return world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/scenarios/paper_room.ini"); }

// A waypoint; spin = true: a full turn in place there after arriving.
struct Waypoint {
  double x, y;
  bool spin;
};

// Car poses along the waypoints: turn in place toward the next one, drive straight to it (v m/s,
// w rad/s, `rate` frames per second).
inline std::vector<Pose2> routePoses(const std::vector<Waypoint>& wps, double yaw0, double v, double w, double rate) {
  std::vector<Pose2> out;
  double x = wps[0].x, y = wps[0].y, yaw = yaw0;
  out.push_back({x, y, yaw});
  const double ds = v / rate, da = w / rate;
  const auto turnBy = [&](double d) {
    const int n = int(std::ceil(std::abs(d) / da));
    const double y0 = yaw;
    for (int i = 1; i <= n; ++i) out.push_back({x, y, y0 + d * i / n});
    yaw = y0 + d;
  };
  for (std::size_t k = 1; k < wps.size(); ++k) {
    const double dx = wps[k].x - x, dy = wps[k].y - y, L = std::hypot(dx, dy);
    if (L > 1e-9) {
      turnBy(wrapToPi(std::atan2(dy, dx) - yaw));
      const int n = int(std::ceil(L / ds));
      const double x0 = x, y0 = y;
      for (int i = 1; i <= n; ++i) out.push_back({x0 + dx * i / n, y0 + dy * i / n, yaw});
      x = wps[k].x, y = wps[k].y;
    }
    if (wps[k].spin) turnBy(2 * kPi);
  }
  return out;
}

// The mapping drive: the corridor loop around the tables, 0.8 m from the walls, 34 m (1355 frames
// at 15 Hz, 0.4 m/s, turns at 0.8 rad/s). Full turns in place at the corners were tried: the tracker
// drifts by about 8 degrees in each (docs/tracker.md), so the atlas would be unusable.
inline std::vector<Pose2> mappingRoute() {
  const double o = 4.2;
  return routePoses({{-o, -o, false}, {o, -o, false}, {o, o, false}, {-o, o, false}, {-o, -o, false}}, 0.0, 0.4, 0.8, 15.0);
}

struct MappingRun {
  vslam::Atlas atlas;
  std::vector<vslam::StampedPose> truth;     // true optical camera pose per frame (t = frame time)
  std::vector<vslam::StampedPose> estimate;  // the tracker's, per frame
  // Per tracked frame at the end of the drive: its keyframe anchor's pose then (keyframePose x T_kc,
  // so after any loop correction); lost frames keep their estimate.
  std::vector<vslam::StampedPose> anchored;
  int frames = 0, lost = 0;
  vslam::TrackerStats stats;                 // the tracker's at the end
  std::vector<std::size_t> loop_frames;      // frames whose keyframe closed a loop
  std::vector<std::size_t> detection_frames; // frames whose keyframe found a verified loop candidate
};

// progress: a line to stderr every 300 frames (frames, lost, keyframes, seconds so far).
inline MappingRun mapRoom(render::Renderer& renderer, const std::vector<Pose2>& route, std::uint64_t seed = 1,
                          bool progress = false, const vslam::TrackerOptions& options = vslam::TrackerOptions()) {
  const auto t0 = std::chrono::steady_clock::now();
  const vslam::RgbdCamera cam = vslam::cameraFor(renderer.intrinsics());
  MappingRun run;
  render::RgbdFrame f;
  std::unique_ptr<vslam::Tracker> tracker;
  std::vector<std::pair<int, Eigen::Isometry3d>> anchors;  // (keyframe, T_kc) per frame
  for (std::size_t k = 0; k < route.size(); ++k) {
    const double t = double(k) / 15.0;
    renderer.render(route[k], t, k, f);
    const Eigen::Isometry3d Twc = vslam::opticalPoseInWorld(f.sensor_in_world);
    if (!tracker) tracker = std::make_unique<vslam::Tracker>(cam, options, seed, Twc);
    const vslam::FrameResult r = tracker->track(vslam::inputFromFrame(f));
    run.truth.push_back({t, Twc});
    run.estimate.push_back({t, r.T_wc});
    anchors.emplace_back(r.reference_keyframe, r.T_kc);
    ++run.frames;
    run.lost += r.state != vslam::TrackingState::Ok;
    if (r.loop_closed) run.loop_frames.push_back(k);
    if (r.loop_detected) run.detection_frames.push_back(k);
    if (progress && (k % 300 == 299 || k + 1 == route.size()))
      std::fprintf(stderr, "mapping: %zu/%zu frames, %d lost, %zu keyframes, %.1f s\n", k + 1, route.size(), run.lost,
                   tracker->stats().keyframes,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  for (std::size_t k = 0; k < anchors.size(); ++k)
    run.anchored.push_back({run.estimate[k].t, anchors[k].first >= 0 ? tracker->keyframePose(anchors[k].first) * anchors[k].second
                                                                       : run.estimate[k].T_wc});
  run.atlas = tracker->atlas();
  run.stats = tracker->stats();
  return run;
}

// Free camera poses: x, y uniform in the room with 0.3 m from the walls, outside every table's
// footprint grown by 0.3 m; yaw uniform; the camera at the car's mount height, level.
inline std::vector<render::Pose3> randomFreePoses(const world::Scenario& s, int n, std::uint64_t seed) {
  Random rng(seed);
  std::vector<render::Pose3> out;
  while (int(out.size()) < n) {
    const double x = rng.uniform(-4.7, 4.7), y = rng.uniform(-4.7, 4.7);
    bool free = true;
    for (const world::Obstacle& o : s.obstacles)  // axis-aligned in the paper room
      free = free && !(std::abs(x - o.center.x) < 0.5 * o.length + 0.3 && std::abs(y - o.center.y) < 0.5 * o.width + 0.3);
    if (!free) continue;
    render::Pose3 p;
    p.x = x, p.y = y, p.z = 0.25, p.yaw = rng.uniform(-kPi, kPi);
    out.push_back(p);
  }
  return out;
}

// An estimated camera pose against the true one: position error (m) and rotation angle (deg).
struct PoseError {
  double m = 0, deg = 0;
  bool within(double maxM, double maxDeg) const { return m <= maxM && deg <= maxDeg; }
};
inline PoseError poseError(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  return {(estimate.translation() - truth.translation()).norm(),
          Eigen::AngleAxisd(estimate.linear().transpose() * truth.linear()).angle() * 180 / kPi};
}

// The same on the floor plane, what the car drives on: the horizontal position error (m), the error
// of the optical axis's heading (deg), and apart from them the height error (m).
struct PlanarPoseError {
  double floor_m = 0, heading_deg = 0, height_m = 0;
  bool within(double maxM, double maxDeg) const { return floor_m <= maxM && heading_deg <= maxDeg; }
};
inline PlanarPoseError planarPoseError(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  const Eigen::Vector3d d = estimate.translation() - truth.translation();
  const Eigen::Vector3d a = estimate.linear().col(2), b = truth.linear().col(2);
  double h = std::atan2(a.y(), a.x()) - std::atan2(b.y(), b.x());
  h = std::atan2(std::sin(h), std::cos(h));
  return {std::hypot(d.x(), d.y()), std::abs(h) * 180 / kPi, std::abs(d.z())};
}

// The bounded search of `run --atlas` (nav::Navigator): from `start`, the view turned counter-
// clockwise by `stepDeg` at a time, at most a full turn, each view given to the same relocalising
// tracker until one relocalises. `at`: the pose of the last view; `turnedDeg`: how far it turned.
inline vslam::FrameResult relocalizeTurning(vslam::Tracker& tracker, render::Renderer& renderer, const render::Pose3& start,
                                            double stepDeg, std::uint64_t frameIndex, render::Pose3& at, double& turnedDeg) {
  render::RgbdFrame f;
  at = start;
  turnedDeg = 0;
  renderer.renderFromPose(at, 0, frameIndex, f);
  vslam::FrameResult r = tracker.track(vslam::inputFromFrame(f));
  while (!r.relocalized && turnedDeg + stepDeg <= 360) {
    turnedDeg += stepDeg;
    at.yaw = start.yaw + turnedDeg * kPi / 180;
    renderer.renderFromPose(at, 0, frameIndex + std::uint64_t(std::lround(turnedDeg)), f);
    r = tracker.track(vslam::inputFromFrame(f));
  }
  return r;
}

}  // namespace paper_room
