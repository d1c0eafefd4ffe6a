// Study tool (not a benchmark): the tracker on a rendered sequence of the paper room with known
// camera poses. Prints ATE and per-frame pose errors.
//   vslam_synthetic_study [frames=120] [noise=1] [amplitude=1] [speed=0.3] [height=1.0] [KEY=VALUE ...]
// KEY=VALUE pairs are [vslam] options.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/render/renderer.h"
#include "lightnav/vslam/render_frames.h"
#include "lightnav/vslam/tracker.h"
#include "lightnav/vslam/trajectory.h"
#include "lightnav/world/scenario_loader.h"

using namespace lightnav;

int main(int argc, char** argv) {
  int frames = 120;
  bool noise = true;
  double amp = 1.0, speed = 0.3, height = 1.0;
  Config cfg;
  int pos = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    if (eq != std::string::npos) {
      const std::string k = a.substr(0, eq), v = a.substr(eq + 1);
      if (k == "frames") frames = std::atoi(v.c_str());
      else if (k == "noise") noise = v != "0";
      else if (k == "amplitude") amp = std::atof(v.c_str());
      else if (k == "speed") speed = std::atof(v.c_str());
      else if (k == "height") height = std::atof(v.c_str());
      else cfg.set("vslam", k, v);
    } else {
      ++pos;
    }
  }
  const world::Scenario s = world::loadScenario(LIGHTNAV_SOURCE_DIR "/scenarios/paper_room.ini");
  render::RenderOptions ro = noise ? render::RenderOptions() : render::RenderOptions::exact();
  render::Renderer renderer(s, ro);
  const vslam::RgbdCamera cam = vslam::cameraFor(renderer.intrinsics());
  const vslam::TrackerOptions opt = vslam::TrackerOptions::load(cfg);
  std::vector<vslam::StampedPose> est, gt;
  Eigen::Isometry3d T0;
  render::RgbdFrame f;
  vslam::Tracker* tracker = nullptr;
  int lost = 0;
  double ms = 0;
  for (int i = 0; i < frames; ++i) {
    const double t = i / 30.0;
    render::Pose3 p;
    p.x = -4.0 + speed * t * std::cos(0.785), p.y = -4.0 + speed * t * std::sin(0.785), p.z = height;
    p.yaw = 0.785 + amp * 0.26 * std::sin(2 * M_PI * 0.5 * t);
    p.pitch = amp * 0.17 * std::sin(2 * M_PI * 0.7 * t) + 0.1;
    p.roll = amp * 0.14 * std::sin(2 * M_PI * 0.4 * t);
    renderer.renderFromPose(p, t, std::uint64_t(i), f);
    const Eigen::Isometry3d Twc = vslam::opticalPoseInWorld(p);
    if (i == 0) {
      T0 = Twc;
      tracker = new vslam::Tracker(cam, opt, 1, Twc);
    }
    const vslam::FrameResult r = tracker->track(vslam::inputFromFrame(f));
    ms += r.ms;
    gt.push_back({t, Twc});
    if (r.state == vslam::TrackingState::Ok) est.push_back({t, r.T_wc});
    else ++lost;
    const Eigen::Isometry3d E = Twc.inverse() * r.T_wc;
    std::printf("%3d %s kf=%d feat=%d f2f=%d dir=%d cull=%d flow=%d/%d map=%d inl=%d  err %.1f mm %.3f deg\n", i,
                vslam::toString(r.state), int(r.keyframe), r.features, r.frame_matches, r.rejected_direction, r.culled_epipolar,
                r.flow_inliers, r.flow_pairs, r.map_matches, r.inliers, 1000 * E.translation().norm(),
                Eigen::AngleAxisd(E.linear()).angle() * 180 / M_PI);
  }
  const auto e = vslam::evaluateTrajectory(est, gt);
  std::printf("frames %d lost %d  ATE %.2f mm (max %.2f)  RPE %.2f mm/s %.3f deg/s  %.2f ms/frame  keyframes %zu\n", frames, lost,
              1000 * e.ate_rmse_m, 1000 * e.ate_max_m, 1000 * e.rpe_m_per_s, e.rpe_deg_per_s, ms / frames, tracker->stats().keyframes);
  delete tracker;
  return 0;
}
