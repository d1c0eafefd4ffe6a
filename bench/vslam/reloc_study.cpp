// Study tool (not a benchmark): relocalisation from random free poses of the paper room in a saved
// atlas (e.g. `lightnav map`'s), with [vslam] options. For every miss: the nearest keyframe whose
// optical axis is within 30 degrees, and an oracle (the relocaliser's internal check run on up to 10
// keyframes near the true pose looking the same way: is it retrieval or matching that fails?).
// build=1: first map the room along the aisle crossings with a full turn at each (spin_all=0: at the
// row ends only; spin_w rad/s), loop closing on, and save the atlas to ATLAS_DIR.
// turn_step=D: a miss turns in place by D degrees at a time (at most a full turn), as `run` does,
// the same tracker on each view.
//   reloc_study ATLAS_DIR [build=1] [turn_step=D] [queries=100] [seed=7] [KEY=VALUE ...]   ([vslam] options)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "lightnav/common/config.h"
#include "paper_room_atlas.h"
#include "atlas_data.h"
#include "relocalizer.h"
#include "lightnav/common/random.h"

using namespace lightnav;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: reloc_study ATLAS_DIR [queries=N] [seed=S] [KEY=VALUE ...]\n");
    return 2;
  }
  int n = 100;
  std::uint64_t seed = 7;
  Config cfg;
  bool build = false, spinAll = true;
  double spinW = 0.8, turnStep = 0;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    const std::string k = a.substr(0, eq), val = a.substr(eq + 1);
    if (k == "queries") n = std::atoi(val.c_str());
    else if (k == "build") build = val != "0";
    else if (k == "spin_all") spinAll = val != "0";
    else if (k == "spin_w") spinW = std::atof(val.c_str());
    else if (k == "turn_step") turnStep = std::atof(val.c_str());
    else if (k == "seed") seed = std::strtoull(val.c_str(), nullptr, 10);
    else cfg.set("vslam", k, val);
  }
  const world::Scenario s = paper_room::scenario();
  render::Renderer renderer(s, render::RenderOptions{});
  const vslam::TrackerOptions opt = vslam::TrackerOptions::load(cfg);
  vslam::Atlas atlas;
  if (build) {
    // The serpentine through the aisle crossings with a full turn at each (x, y in -4.25 -1.5 1.5 4.25).
    const double c[4] = {-4.25, -1.5, 1.5, 4.25};
    std::vector<paper_room::Waypoint> wps;
    for (int r = 0; r < 4; ++r)
      for (int i = 0; i < 4; ++i) wps.push_back({c[r % 2 ? 3 - i : i], c[r], spinAll || i == 0 || i == 3});
    vslam::TrackerOptions mo = opt;
    mo.loop.enabled = true;
    paper_room::MappingRun run = paper_room::mapRoom(renderer, paper_room::routePoses(wps, 0.0, 0.4, spinW, 15.0), 1, true, mo);
    double worst = 0;
    for (std::size_t k = 0; k < run.truth.size(); ++k)
      worst = std::max(worst, (run.anchored[k].T_wc.translation() - run.truth[k].T_wc.translation()).norm());
    const vslam::GlobalBaReport ba = run.atlas.globalBundleAdjustment();
    std::printf("mapping: %d frames, %d lost, %zu loops, max anchored error %.3f m; %zu keyframes; BA %.1f -> %.1f\n", run.frames,
                run.lost, run.loop_frames.size(), worst, run.atlas.keyframeCount(), ba.cost_before, ba.cost_after);
    run.atlas.save(argv[1]);
    atlas = std::move(run.atlas);
  } else {
    atlas = vslam::Atlas::load(argv[1]);
  }
  const vslam::RgbdCamera cam = vslam::cameraFor(renderer.intrinsics());
  const auto kfs = atlas.keyframePoses();
  const auto poses = paper_room::randomFreePoses(s, n, seed);
  // The oracle's check with the atlas's camera and pyramid.
  const auto& d = vslam::detail::AtlasAccess::data(atlas);
  vslam::ExtractorOptions eo = opt.extractor;
  eo.levels = d.levels, eo.scale = d.scale;
  const vslam::FeatureExtractor extractor(d.camera, eo);
  std::vector<double> invSigma2;
  for (int l = 0; l < d.levels; ++l) invSigma2.push_back(extractor.levelInvSigma2(l));
  const vslam::detail::Relocalizer oracle(d.camera, opt, invSigma2);
  render::RgbdFrame f;
  int ok = 0, good = 0, turnOk = 0, turnGood = 0, turnPlanarGood = 0;
  std::vector<double> ms, turns;
  for (std::size_t q = 0; q < poses.size(); ++q) {
    renderer.renderFromPose(poses[q], 0, 100000 + q, f);
    const Eigen::Isometry3d T = vslam::opticalPoseInWorld(poses[q]);
    vslam::Tracker t(cam, opt, atlas, 1);
    const vslam::FrameResult r = t.track(vslam::inputFromFrame(f));
    ms.push_back(r.ms);
    if (turnStep > 0) {
      vslam::Tracker tt(cam, opt, atlas, 1);
      render::Pose3 at;
      double turned = 0;
      const vslam::FrameResult rt = paper_room::relocalizeTurning(tt, renderer, poses[q], turnStep, 200000 + q * 1000, at, turned);
      if (rt.relocalized) {
        const paper_room::PoseError err = paper_room::poseError(rt.T_wc, vslam::opticalPoseInWorld(at));
        const paper_room::PlanarPoseError planar = paper_room::planarPoseError(rt.T_wc, vslam::opticalPoseInWorld(at));
        ++turnOk, turnGood += err.within(0.05, 2.0), turnPlanarGood += planar.within(0.05, 2.0), turns.push_back(turned);
        std::printf("query %zu: with the turn search relocalised after %.0f deg: error %.3f m %.2f deg, %d inliers, keyframe %d, %d candidates;"
                    " on the floor %.3f m %.2f deg, height %.3f m\n",
                    q, turned, err.m, err.deg, rt.inliers, rt.reference_keyframe, rt.reloc_candidates, planar.floor_m,
                    planar.heading_deg, planar.height_m);
      } else {
        std::printf("query %zu: with the turn search not relocalised in a full turn\n", q);
      }
    }
    // Nearest keyframe whose optical axis is within 30 degrees of the query's.
    double nearest = 1e9;
    for (const auto& k : kfs) {
      const double ang = std::acos(std::clamp(k.T_wc.linear().col(2).dot(T.linear().col(2)), -1.0, 1.0));
      if (ang < 30 * kPi / 180) nearest = std::min(nearest, (k.T_wc.translation() - T.translation()).norm());
    }
    if (!r.relocalized) {
      // Oracle: the keyframes near the true pose looking the same way, verified in turn.
      const vslam::FeatureSet fs = extractor.extract(vslam::inputFromFrame(f));
      std::vector<std::pair<double, int>> near;
      for (const auto& k : d.map.keyframes) {
        const Eigen::Isometry3d W = k.T_cw.inverse();
        const double dd = (W.translation() - T.translation()).norm(), c = W.linear().col(2).dot(T.linear().col(2));
        if (dd < 3 && c > std::cos(0.9)) near.emplace_back(dd + 2 * (1 - c), k.id);
      }
      std::sort(near.begin(), near.end());
      Random rng(3);
      int best = 0, tried = 0;
      for (std::size_t i = 0; i < near.size() && i < 10; ++i, ++tried) {
        const auto rr = oracle.verify(d.map, fs, near[i].second, 1 << 30, 6, rng);
        best = std::max(best, rr.ok ? rr.inliers : 0);
      }
      std::printf("query %zu (%.2f %.2f %.0f deg): not relocalised, %d candidates; nearest keyframe within 30 deg %.2f m; oracle %d tried, best %d inliers\n", q,
                  poses[q].x, poses[q].y, poses[q].yaw * 180 / kPi, r.reloc_candidates, nearest, tried, best);
      continue;
    }
    ++ok;
    const paper_room::PoseError err = paper_room::poseError(r.T_wc, T);
    good += err.within(0.05, 2.0);
    std::printf("query %zu (%.2f %.2f %.0f deg): error %.3f m %.2f deg, %d inliers, %.1f ms; nearest keyframe %.2f m\n", q,
                poses[q].x, poses[q].y, poses[q].yaw * 180 / kPi, err.m, err.deg, r.inliers, r.ms, nearest);
  }
  std::sort(ms.begin(), ms.end());
  std::sort(turns.begin(), turns.end());
  if (turnStep > 0)
    std::printf("with the turn search (%.0f deg steps): relocalised %d/%zu, within 5 cm and 2 deg %d; median turn %.0f deg;"
                " on the floor plane within 5 cm and 2 deg %d\n", turnStep,
                turnOk, poses.size(), turnGood, turns.empty() ? 0.0 : turns[turns.size() / 2], turnPlanarGood);
  std::printf("relocalised %d/%zu, within 5 cm and 2 deg %d; track() median %.1f ms\n", ok, poses.size(), good,
              ms.empty() ? 0.0 : ms[ms.size() / 2]);
}
