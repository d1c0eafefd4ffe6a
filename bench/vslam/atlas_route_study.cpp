// Study tool (not a benchmark): the tracker's drift over mapping routes of the paper room.
//   atlas_route_study [spin_w=0.8] [rate=15] [spins=1] [v=0.4] [KEY=VALUE ...]   ([vslam] options)
// Prints the position and angle error at every 150th frame and the maximum.
#include <cstdio>
#include "lightnav/common/config.h"
#include "lightnav/common/random.h"
#include <cstdlib>
#include <string>

#include "paper_room_atlas.h"

using namespace lightnav;

int main(int argc, char** argv) {
  double w = 0.8, rate = 15, v = 0.4;
  bool spins = true;
  Config cfg;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    const std::string k = a.substr(0, eq), val = a.substr(eq + 1);
    if (k == "spin_w") w = std::atof(val.c_str());
    else if (k == "rate") rate = std::atof(val.c_str());
    else if (k == "spins") spins = val != "0";
    else if (k == "v") v = std::atof(val.c_str());
    else cfg.set("vslam", k, val);
  }
  const world::Scenario s = paper_room::scenario();
  render::Renderer renderer(s, render::RenderOptions{});
  const double o = 4.2;
  const auto route = paper_room::routePoses(
      {{-o, -o, spins}, {0, -o, spins}, {o, -o, spins}, {o, 0, spins}, {o, o, spins}, {0, o, spins}, {-o, o, spins}, {-o, 0, spins},
       {-o, -o, false}},
      0.0, v, w, rate);
  const vslam::RgbdCamera cam = vslam::cameraFor(renderer.intrinsics());
  std::unique_ptr<vslam::Tracker> tracker;
  render::RgbdFrame f;
  double worst = 0;
  std::vector<Eigen::Isometry3d> est, tru;
  for (std::size_t k = 0; k < route.size(); ++k) {
    renderer.render(route[k], double(k) / rate, k, f);
    const Eigen::Isometry3d T = vslam::opticalPoseInWorld(f.sensor_in_world);
    if (!tracker) tracker = std::make_unique<vslam::Tracker>(cam, vslam::TrackerOptions(), 1, T);
    const vslam::FrameResult r = tracker->track(vslam::inputFromFrame(f));
    const auto [e, a] = paper_room::poseError(r.T_wc, T);
    worst = std::max(worst, e);
    est.push_back(r.T_wc), tru.push_back(T);
    if (k % 150 == 0 || r.state != vslam::TrackingState::Ok)
      std::printf("frame %zu car (%.2f %.2f %.0f): %s error %.3f m %.2f deg\n", k, route[k].x, route[k].y, route[k].theta * 180 / kPi,
                  toString(r.state), e, a);
  }
  std::printf("%zu frames, max position error %.3f m\n", route.size(), worst);
  // Relocalisation near the route: offsets of up to 0.3 m and 20 deg from random route frames.
  // Errors against the truth and against the truth carried into the atlas's (drifted) frame by the
  // tracker's estimate at that route frame (the relocaliser's own error).
  const vslam::Atlas atlas = tracker->atlas();
  const vslam::TrackerOptions ropt = vslam::TrackerOptions::load(cfg);
  Random rng(5);
  int ok = 0, good = 0, goodLocal = 0;
  const int n = 60;
  for (int q = 0; q < n; ++q) {
    const std::size_t k = std::size_t(rng.uniform(0, double(route.size() - 1)));
    render::Pose3 p = vslam::sensorPoseOfOptical(tru[k]);
    p.x += rng.uniform(-0.3, 0.3), p.y += rng.uniform(-0.3, 0.3), p.yaw += rng.uniform(-0.35, 0.35);
    renderer.renderFromPose(p, 0, 100000 + q, f);
    const Eigen::Isometry3d T = vslam::opticalPoseInWorld(p);
    vslam::Tracker t(cam, ropt, atlas, 1);
    const vslam::FrameResult r = t.track(vslam::inputFromFrame(f));
    if (!r.relocalized) {
      std::printf("query %d near frame %zu: not relocalised (%d candidates)\n", q, k, r.reloc_candidates);
      continue;
    }
    ++ok;
    const Eigen::Isometry3d Tl = est[k] * tru[k].inverse() * T;
    const double e = paper_room::poseError(r.T_wc, T).m;
    const auto [el, al] = paper_room::poseError(r.T_wc, Tl);
    good += e < 0.05;
    goodLocal += el < 0.05 && al < 2;
    std::printf("query %d near frame %zu: error %.3f m; in the atlas frame %.3f m %.2f deg, %d inliers, %.1f ms\n", q, k, e, el, al, r.inliers, r.ms);
  }
  std::printf("relocalised %d/%d, within 5 cm of the truth %d, within 5 cm 2 deg in the atlas frame %d\n", ok, n, good, goodLocal);
}
