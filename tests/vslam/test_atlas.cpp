// The atlas (save/load, strict loading, full BA) and relocalisation in it, on the paper room
// (docs/tracker.md "Atlas and relocalisation"). The atlas is built once by a mapping drive (rendered
// frames at true poses, the tracker estimating its own poses from the known first pose).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "lightnav/common/error.h"
#include "paper_room_atlas.h"

namespace {

using namespace lightnav;
using namespace lightnav::vslam;

std::string scratchDir(const std::string& name) {
  const std::string d = std::string(LIGHTNAV_BINARY_DIR) + "/test_scratch/atlas_" + name;
  std::system(("rm -rf '" + d + "' && mkdir -p '" + d + "'").c_str());
  return d;
}

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
void writeBytes(const std::string& path, const std::string& b) { std::ofstream(path, std::ios::binary) << b; }

struct Shared {
  world::Scenario scenario = paper_room::scenario();
  render::Renderer renderer{scenario, render::RenderOptions{}};
  paper_room::MappingRun run;
  Atlas refined;            // after the full BA
  GlobalBaReport ba;
  double costBefore = 0, costAfter = 0;
  Shared() {
    run = paper_room::mapRoom(renderer, paper_room::mappingRoute());
    refined = run.atlas;
    costBefore = refined.reprojectionCost();
    ba = refined.globalBundleAdjustment();
    costAfter = refined.reprojectionCost();
  }
};
Shared& shared() {
  static Shared s;
  return s;
}

double angleDeg(const Eigen::Matrix3d& R) { return rad2deg(Eigen::AngleAxisd(R).angle()); }

TEST(Atlas, MappingDriveBuildsAnAtlas) {
  const Shared& s = shared();
  std::printf("mapping drive: %d frames, %d lost, %zu keyframes, %zu points\n", s.run.frames, s.run.lost,
              s.run.atlas.keyframeCount(), s.run.atlas.pointCount());
  EXPECT_EQ(s.run.lost, 0);
  EXPECT_GT(s.run.atlas.keyframeCount(), 30u);
  EXPECT_GT(s.run.atlas.pointCount(), 5000u);
  // Keyframe poses against the truth at their frame times (no loop closing: the drift of the drive).
  const auto worstError = [&](const Atlas& a) {
    double worst = 0;
    for (const StampedPose& k : a.keyframePoses()) {
      const std::size_t f = std::size_t(std::lround(k.t * 15.0));
      worst = std::max(worst, (k.T_wc.translation() - s.run.truth[f].T_wc.translation()).norm());
    }
    return worst;
  };
  const double before = worstError(s.run.atlas), after = worstError(s.refined);
  std::printf("keyframe position error: max %.3f m before the full BA, %.3f m after\n", before, after);
  EXPECT_LT(before, 1.0);
  EXPECT_LT(after, 1.0);
}

// A full turn on the spot, then a drive: the turn's keyframes follow each other at most
// keyframe_max_angle_deg apart (and one frame's turn), and the heading stays within a degree of the
// truth. Without the angle rule the temporary points keep the tracked count high through the turn
// and keyframes come 50 degrees apart, sharing only their images' edges: a weak link the local BA
// can bend (in a random room's corner by 1.2 degrees, which the whole map then kept).
TEST(Tracker, ATurnOnTheSpotKeepsItsKeyframesCloseAndItsHeading) {
  const world::Scenario scenario = paper_room::scenario();
  render::Renderer renderer(scenario, render::RenderOptions{});
  const std::vector<Pose2> route =
      paper_room::routePoses({{-4.2, -4.2, false}, {-3.7, -4.2, true}, {-1.7, -4.2, false}}, 0.0, 0.4, 0.8, 15.0);
  const auto worstHeading = [&](const vslam::TrackerOptions& o, double& widestGap) {
    const paper_room::MappingRun run = paper_room::mapRoom(renderer, route, 1, false, o);
    EXPECT_EQ(run.lost, 0);
    double worst = 0;
    for (std::size_t k = 0; k < run.estimate.size(); ++k)
      worst = std::max(worst, paper_room::planarPoseError(run.estimate[k].T_wc, run.truth[k].T_wc).heading_deg);
    const std::vector<StampedPose> kfs = run.atlas.keyframePoses();
    widestGap = 0;
    for (std::size_t k = 1; k < kfs.size(); ++k)
      widestGap = std::max(widestGap, angleDeg(kfs[k - 1].T_wc.linear().transpose() * kfs[k].T_wc.linear()));
    return worst;
  };
  vslam::TrackerOptions withRule, without;
  without.keyframe_max_angle_deg = 0;
  double gapWith = 0, gapWithout = 0;
  const double headingWith = worstHeading(withRule, gapWith), headingWithout = worstHeading(without, gapWithout);
  std::printf("turn on the spot: worst heading error %.2f deg, widest keyframe gap %.1f deg (without the angle "
              "rule: %.2f deg, %.1f deg)\n", headingWith, gapWith, headingWithout, gapWithout);
  EXPECT_LE(gapWith, withRule.keyframe_max_angle_deg + 5);  // one 15 Hz frame turns 3 degrees
  EXPECT_LT(headingWith, 1.0);
  EXPECT_GT(gapWithout, 45.0);
}

// Three full turns on one spot, then a drive: the later turns see what the first saw, so some of
// the keyframes are redundant and culled (with two other observers per point: at lightnav's keyframe
// density the default three are rarely reached, docs/tracker.md). What stays must still do the
// map's jobs: every frame, anchored to its keyframe (culled or not), stays where the truth is; the
// atlas passes its loader's consistency checks; and views from the spot relocalise in it. Measured:
// 37 of 45 keyframes kept, worst anchored frame 6.6 mm (6.7 without culling), 9/12 views both ways.
TEST(Atlas, KeyframeCullingDropsTheRedundantLookAroundAndKeepsTheMapsJobs) {
  const world::Scenario scenario = paper_room::scenario();
  render::Renderer renderer(scenario, render::RenderOptions{});
  const std::vector<Pose2> route =
      paper_room::routePoses({{-4.2, -4.2, false}, {-3.7, -4.2, true}, {-3.7, -4.2, true}, {-3.7, -4.2, true}, {-1.7, -4.2, false}}, 0.0, 0.4, 0.8, 15.0);
  TrackerOptions culling, keeping;
  culling.keyframe_culling = true;
  culling.keyframe_culling_observers = 2;
  keeping.keyframe_culling = false;
  const paper_room::MappingRun on = paper_room::mapRoom(renderer, route, 1, false, culling);
  const paper_room::MappingRun off = paper_room::mapRoom(renderer, route, 1, false, keeping);
  const auto worstAnchored = [](const paper_room::MappingRun& run) {
    double worst = 0;
    for (std::size_t k = 0; k < run.anchored.size(); ++k)
      worst = std::max(worst, (run.anchored[k].T_wc.translation() - run.truth[k].T_wc.translation()).norm());
    return worst;
  };
  const double worstOn = worstAnchored(on), worstOff = worstAnchored(off);
  std::printf("three turns on the spot: %zu of %zu keyframes kept with culling (%zu without); worst anchored frame "
              "%.1f mm (%.1f mm without)\n", on.atlas.keyframeCount(), on.stats.keyframes, off.atlas.keyframeCount(),
              1e3 * worstOn, 1e3 * worstOff);
  EXPECT_EQ(on.lost, 0);
  EXPECT_EQ(off.stats.keyframes_culled, 0u);
  EXPECT_EQ(on.atlas.keyframeCount() + on.stats.keyframes_culled, on.atlas.keyframePoses().size());
  EXPECT_LE(double(on.atlas.keyframeCount()), 0.9 * double(off.atlas.keyframeCount()));
  EXPECT_LT(worstOn, worstOff + 0.01);
  EXPECT_LT(worstOn, 0.05);

  const std::string d = scratchDir("culled");
  on.atlas.save(d);
  const Atlas loaded = Atlas::load(d);  // throws on an observation or covisibility link to a culled keyframe
  ASSERT_EQ(loaded.keyframePoses().size(), on.atlas.keyframePoses().size());

  // Views from the spot, every 30 degrees: the culled atlas relocalises them as the full one does
  // (a view of the corner's two walls alone is refused by the plane check in both).
  const RgbdCamera cam = cameraFor(renderer.intrinsics());
  const auto relocalised = [&](const Atlas& atlas) {
    render::RgbdFrame f;
    int good = 0;
    for (int q = 0; q < 12; ++q) {
      render::Pose3 p;
      p.x = -3.7, p.y = -4.2, p.z = 0.25, p.yaw = 2 * kPi * q / 12 + 0.1;
      renderer.renderFromPose(p, 0, 200000 + std::uint64_t(q), f);
      Tracker t(cam, TrackerOptions(), atlas, 1);
      const FrameResult r = t.track(inputFromFrame(f));
      good += r.relocalized && (r.T_wc.translation() - opticalPoseInWorld(p).translation()).norm() <= 0.05;
    }
    return good;
  };
  const int goodOn = relocalised(loaded), goodOff = relocalised(off.atlas);
  std::printf("views from the spot relocalised within 5 cm: %d/12 in the culled atlas, %d/12 in the full one\n", goodOn, goodOff);
  EXPECT_GE(goodOn, goodOff - 1);
  EXPECT_GE(goodOn, 6);
}

TEST(Atlas, FullBundleAdjustmentLowersTheCostAndKeepsTheOrigin) {
  const Shared& s = shared();
  std::printf("full BA: %d keyframes (+%d fixed), %d points, %d observations, %d outliers, cost %.1f -> %.1f (first pass) "
              "-> %.1f, %.0f ms\n",
              s.ba.keyframes, s.ba.fixed_keyframes, s.ba.points, s.ba.observations, s.ba.outliers_removed, s.ba.cost_before,
              s.ba.cost_first_pass, s.ba.cost_after, s.ba.ms);
  EXPECT_EQ(s.ba.fixed_keyframes, 1);
  EXPECT_EQ(s.ba.origin_keyframe, 0);
  EXPECT_EQ(s.ba.keyframes + 1, int(s.run.atlas.keyframeCount()));
  EXPECT_LT(s.ba.cost_first_pass, s.ba.cost_before);  // same observations
  EXPECT_LT(s.costAfter, s.costBefore);
  const auto before = s.run.atlas.keyframePoses(), after = s.refined.keyframePoses();
  ASSERT_EQ(before.size(), after.size());
  EXPECT_TRUE(before[0].T_wc.matrix() == after[0].T_wc.matrix());  // bit-identical
  double moved = 0;
  for (std::size_t i = 1; i < before.size(); ++i) moved = std::max(moved, (before[i].T_wc.translation() - after[i].T_wc.translation()).norm());
  EXPECT_GT(moved, 0.0);
}

TEST(Atlas, SaveLoadRoundTrip) {
  const Atlas& a = shared().refined;
  const std::string d = scratchDir("roundtrip");
  a.save(d + "/one");
  const Atlas b = Atlas::load(d + "/one");
  ASSERT_EQ(a.keyframeCount(), b.keyframeCount());
  ASSERT_EQ(a.pointCount(), b.pointCount());
  const auto ka = a.keyframePoses(), kb = b.keyframePoses();
  for (std::size_t i = 0; i < ka.size(); ++i) {
    EXPECT_EQ(ka[i].t, kb[i].t);
    EXPECT_TRUE(ka[i].T_wc.matrix() == kb[i].T_wc.matrix()) << i;
  }
  EXPECT_TRUE(a.pointPositions() == b.pointPositions());
  EXPECT_TRUE(a.pointDescriptors() == b.pointDescriptors());
  EXPECT_EQ(a.reprojectionCost(), b.reprojectionCost());
  EXPECT_EQ(b.camera().fx, a.camera().fx);
  b.save(d + "/two");
  EXPECT_EQ(readBytes(d + "/one/atlas.bin"), readBytes(d + "/two/atlas.bin"));
}

void expectLoadError(const std::string& dir, const std::string& fragment) {
  try {
    Atlas::load(dir);
    ADD_FAILURE() << "no error for " << dir << " (" << fragment << ")";
  } catch (const Error& e) {
    const std::string w = e.what();
    EXPECT_EQ(w.find('\n'), std::string::npos) << w;
    EXPECT_EQ(w.rfind(dir + "/atlas.bin: ", 0), 0u) << w;
    EXPECT_NE(w.find(fragment), std::string::npos) << w;
  }
}

TEST(Atlas, DamagedFilesAreOneLineErrors) {
  const std::string d = scratchDir("damaged");
  shared().run.atlas.save(d + "/good");
  const std::string good = readBytes(d + "/good/atlas.bin");
  ASSERT_GT(good.size(), 1000u);
  const auto variant = [&](const std::string& name, const std::string& bytes) {
    std::system(("mkdir -p '" + d + "/" + name + "'").c_str());
    writeBytes(d + "/" + name + "/atlas.bin", bytes);
    return d + "/" + name;
  };
  expectLoadError(d + "/missing", "no such file");
  expectLoadError(variant("empty", ""), "truncated");
  expectLoadError(variant("header", good.substr(0, 20)), "truncated");
  expectLoadError(variant("half", good.substr(0, good.size() / 2)), "truncated");
  expectLoadError(variant("cut", good.substr(0, good.size() - 1)), "truncated");
  expectLoadError(variant("longer", good + "x"), "trailing bytes");
  std::string magic = good;
  magic[0] = 'X';
  expectLoadError(variant("magic", magic), "wrong magic");
  std::string version = good;
  version[8] = 3;
  expectLoadError(variant("version", version), "format version 3");
  // A bit flipped anywhere in the payload: the CRC.
  for (std::size_t at : {std::size_t(24), std::size_t(100), good.size() / 3, good.size() - 1}) {
    std::string flip = good;
    flip[at] = char(flip[at] ^ 0x10);
    expectLoadError(variant("flip" + std::to_string(at), flip), "CRC-32");
  }
  // A huge length field: rejected before anything is allocated.
  std::string len = good;
  for (int i = 16; i < 24; ++i) len[std::size_t(i)] = char(0xff);
  expectLoadError(variant("length", len), "truncated");
}

// Relocalisation near the mapped route (offsets up to 0.3 m and 20 degrees from random route
// frames): the relocaliser's own accuracy, in the atlas's frame (the truth carried into it by the
// tracker's estimate at that route frame, which removes the mapping drift). The relocalisation target
// (100 random free poses, errors against the truth) is measured by bench_reloc (docs/tracker.md).
TEST(Relocalization, NearTheRouteInTheAtlasFrame) {
  Shared& s = shared();
  const RgbdCamera cam = cameraFor(s.renderer.intrinsics());
  Random rng(5);
  const int n = 60;
  int ok = 0, good = 0;
  std::vector<double> errPos, errDeg, ms;
  render::RgbdFrame f;
  for (int q = 0; q < n; ++q) {
    const std::size_t k = std::size_t(rng.uniform(0, double(s.run.truth.size() - 1)));
    render::Pose3 p = sensorPoseOfOptical(s.run.truth[k].T_wc);
    p.x += rng.uniform(-0.3, 0.3), p.y += rng.uniform(-0.3, 0.3), p.yaw += rng.uniform(-0.35, 0.35);
    s.renderer.renderFromPose(p, 0, 100000 + std::uint64_t(q), f);
    const Eigen::Isometry3d inAtlas = s.run.estimate[k].T_wc * s.run.truth[k].T_wc.inverse() * opticalPoseInWorld(p);
    Tracker t(cam, TrackerOptions(), s.refined, 1);
    const FrameResult r = t.track(inputFromFrame(f));
    ms.push_back(r.ms);
    if (!r.relocalized) continue;
    ++ok;
    const double e = (r.T_wc.translation() - inAtlas.translation()).norm();
    const double a = angleDeg(r.T_wc.linear().transpose() * inAtlas.linear());
    errPos.push_back(e), errDeg.push_back(a);
    good += e <= 0.05 && a <= 2.0;
    if (!(e <= 0.05 && a <= 2.0)) std::printf("  query %d near frame %zu: error %.3f m %.2f deg, %d inliers\n", q, k, e, a, r.inliers);
  }
  const auto quantile = [](std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(p * double(v.size())))];
  };
  std::printf("near the route: relocalised %d/%d, within 5 cm and 2 deg %d; position error median %.1f mm, 90%% %.1f mm; "
              "angle median %.2f deg; track() median %.1f ms\n",
              ok, n, good, 1e3 * quantile(errPos, 0.5), 1e3 * quantile(errPos, 0.9), quantile(errDeg, 0.5), quantile(ms, 0.5));
  EXPECT_GE(ok, n * 7 / 10);
  EXPECT_GE(good, ok * 95 / 100);
  EXPECT_LT(quantile(errPos, 0.5), 0.02);
}

// No false positive: a textureless frame and a frame of random texture with flat depth.
TEST(Relocalization, UnrelatedFramesDoNotRelocalise) {
  Shared& s = shared();
  const RgbdCamera cam = cameraFor(s.renderer.intrinsics());
  Tracker t(cam, TrackerOptions(), s.refined, 1);
  RgbdInput blank;
  blank.width = cam.width, blank.height = cam.height;
  blank.gray.assign(std::size_t(cam.width * cam.height), 128);
  blank.depth.assign(std::size_t(cam.width * cam.height), 2000);
  FrameResult r = t.track(blank);
  EXPECT_FALSE(r.relocalized);
  EXPECT_EQ(r.state, TrackingState::Lost);
  RgbdInput noise = blank;
  Random rng(3);
  for (auto& g : noise.gray) g = std::uint8_t(rng.nextU64() & 0xff);
  for (int k = 0; k < 5; ++k) {
    noise.timestamp = 0.1 * (k + 1);
    r = t.track(noise);
    EXPECT_FALSE(r.relocalized);
    EXPECT_EQ(r.state, TrackingState::Lost);
    EXPECT_EQ(r.reason, "relocalizing");
  }
  EXPECT_TRUE(t.relocalizing());
}

// Relocalised, the tracker goes on tracking a short drive against the atlas; a blank stretch makes
// it lose track, and it relocalises again instead of starting a new map.
TEST(Relocalization, TrackingContinuesAndRecoversMidRun) {
  Shared& s = shared();
  const RgbdCamera cam = cameraFor(s.renderer.intrinsics());
  Tracker t(cam, TrackerOptions(), s.refined, 1);
  render::RgbdFrame f;
  double worst = 0;
  int relocalised = 0;
  for (int k = 0; k < 45; ++k) {
    const double tt = k / 30.0;
    const Pose2 car{-3.6 + 0.3 * tt, -4.1 + 0.05 * tt, 0.15 + 0.2 * std::sin(2.0 * tt)};
    s.renderer.render(car, tt, std::uint64_t(200000 + k), f);
    RgbdInput in = inputFromFrame(f);
    if (k >= 30 && k < 37) std::fill(in.gray.begin(), in.gray.end(), std::uint8_t(90));  // a blank stretch
    const FrameResult r = t.track(in);
    relocalised += r.relocalized;
    if (k == 0) {
      EXPECT_TRUE(r.relocalized) << r.reason;
    }
    if (k < 30 || k >= 37) {
      ASSERT_EQ(r.state, TrackingState::Ok) << "frame " << k << ": " << r.reason;
      worst = std::max(worst, (r.T_wc.translation() - opticalPoseInWorld(f.sensor_in_world).translation()).norm());
    }
  }
  std::printf("drive after relocalisation: max position error %.1f mm, %d relocalisations\n", 1000 * worst, relocalised);
  EXPECT_LT(worst, 0.05);
  EXPECT_EQ(relocalised, 2);
  EXPECT_EQ(t.stats().maps_started, 0u);
}

TEST(Relocalization, AtlasOfAnotherCameraIsAnError) {
  RgbdCamera other = shared().refined.camera();
  other.fx *= 1.1;
  EXPECT_THROW(Tracker(other, TrackerOptions(), shared().refined, 1), Error);
  EXPECT_THROW(Tracker(other, TrackerOptions(), Atlas(), 1), Error);
}

}  // namespace

namespace {

// Views dominated by the tiled floor (the camera pitched down at route poses): the floor's identical
// tiles match at many poses a whole tile apart, and without reloc_min_spread some of these views
// relocalise at such a wrong pose, held up by floor points alone; with it every accepted pose is
// right (errors in the atlas's frame, as NearTheRouteInTheAtlasFrame).
TEST(Relocalization, PoseOnOnePlaneAloneIsRefused) {
  Shared& s = shared();
  const RgbdCamera cam = cameraFor(s.renderer.intrinsics());
  TrackerOptions noCheck;
  noCheck.reloc.min_spread = 0;
  int views = 0, acceptedWith = 0, wrongWith = 0, acceptedWithout = 0, wrongWithout = 0;
  render::RgbdFrame f;
  const auto wrong = [](const FrameResult& r, const Eigen::Isometry3d& T) {
    return (r.T_wc.translation() - T.translation()).norm() > 0.2 || angleDeg(r.T_wc.linear().transpose() * T.linear()) > 3.0;
  };
  for (std::size_t k = 0; k < s.run.truth.size(); k += 5) {
    render::Pose3 p = sensorPoseOfOptical(s.run.truth[k].T_wc);
    p.pitch = 0.45;  // 26 degrees down: the upper edge of the view 1.4 degrees below the horizon
    s.renderer.renderFromPose(p, 0, 300000 + k, f);
    const RgbdInput in = inputFromFrame(f);
    // The view's pose in the atlas's frame: carried by the mapping estimate at route frame k.
    const Eigen::Isometry3d T = s.run.estimate[k].T_wc * s.run.truth[k].T_wc.inverse() * opticalPoseInWorld(p);
    Tracker with(cam, TrackerOptions(), s.refined, 1), without(cam, noCheck, s.refined, 1);
    const FrameResult a = with.track(in), b = without.track(in);
    ++views;
    acceptedWith += a.relocalized, wrongWith += a.relocalized && wrong(a, T);
    acceptedWithout += b.relocalized, wrongWithout += b.relocalized && wrong(b, T);
  }
  std::printf("floor views: %d; with the spread check %d relocalised, %d wrong; without it %d, %d wrong\n", views, acceptedWith,
              wrongWith, acceptedWithout, wrongWithout);
  // Measured: 271 views (every fifth route frame); with the check 131 relocalised, none wrong;
  // without it 142, 8 wrong.
  EXPECT_EQ(wrongWith, 0);
  EXPECT_GE(wrongWithout, 2);
  EXPECT_GT(acceptedWith, 30);
}

// The free-space check (reloc_max_see_through). Views at route poses, each also with its depth
// image changed the way an alias looks: the readings beyond the view's median pushed 2 m farther
// (the same near features, the room around them elsewhere). Without the check the near features
// alone relocalise some of the changed views; with it none, while it refuses no unchanged view.
TEST(Relocalization, PoseWhoseDepthSeesThroughTheMapIsRefused) {
  Shared& s = shared();
  const RgbdCamera cam = cameraFor(s.renderer.intrinsics());
  TrackerOptions noCheck;
  noCheck.reloc.max_see_through = 1.0;
  int views = 0, rightWith = 0, rightWithout = 0, changedWith = 0, changedWithout = 0;
  render::RgbdFrame f;
  for (std::size_t k = 0; k < s.run.truth.size(); k += 20) {
    s.renderer.renderFromPose(sensorPoseOfOptical(s.run.truth[k].T_wc), 0, 400000 + k, f);
    const RgbdInput in = inputFromFrame(f);
    RgbdInput changed = in;
    std::vector<std::uint16_t> valid;
    for (std::uint16_t d : in.depth)
      if (d > 0) valid.push_back(d);
    if (valid.empty()) continue;
    std::nth_element(valid.begin(), valid.begin() + valid.size() / 2, valid.end());
    const std::uint16_t median = valid[valid.size() / 2];
    for (std::uint16_t& d : changed.depth)
      if (d > median) d = std::uint16_t(std::min(65535.0, d + 2.0 * cam.depth_factor));
    ++views;
    const auto relocalised = [&](const TrackerOptions& o, const RgbdInput& frame) {
      Tracker t(cam, o, s.refined, 1);
      return t.track(frame).relocalized;
    };
    rightWith += relocalised(TrackerOptions(), in), rightWithout += relocalised(noCheck, in);
    changedWith += relocalised(TrackerOptions(), changed), changedWithout += relocalised(noCheck, changed);
  }
  std::printf("route views: %d; relocalised with the free-space check %d, without %d; with the far depth moved: with %d, without %d\n",
              views, rightWith, rightWithout, changedWith, changedWithout);
  // Measured: 68 views; 57 relocalised with and without the check; changed: none with it, 39 without.
  EXPECT_EQ(changedWith, 0);
  EXPECT_GE(changedWithout, 3);
  EXPECT_EQ(rightWith, rightWithout);
  EXPECT_GT(rightWith, views / 2);
}

TEST(Relocalization, OptionsAreReadAndValidated) {
  using namespace lightnav;
  Config ok;
  ok.set("vslam", "reloc_candidates", "3");
  ok.set("vslam", "reloc_min_inliers", "40");
  ok.set("vslam", "reloc_ratio", "0.7");
  ok.set("vslam", "reloc_min_spread", "0.05");
  ok.set("vslam", "reloc_max_see_through", "0.1");
  const vslam::TrackerOptions o = vslam::TrackerOptions::load(ok);
  EXPECT_EQ(o.reloc.candidates, 3);
  EXPECT_EQ(o.reloc.min_inliers, 40);
  EXPECT_EQ(o.reloc.ratio, 0.7);
  EXPECT_EQ(o.reloc.min_spread, 0.05);
  EXPECT_EQ(o.reloc.max_see_through, 0.1);
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"reloc_candidates", "0"}, {"reloc_min_inliers", "2"}, {"reloc_ratio", "1.5"}, {"reloc_vocabulary", "x"},
           {"reloc_max_distance", "300"}, {"reloc_ransac_iterations", "0"}, {"reloc_covisible", "-1"}, {"reloc_min_spread", "-0.1"},
           {"reloc_max_see_through", "1.5"}}) {
    Config bad;
    bad.set("vslam", key, value);
    try {
      vslam::TrackerOptions::load(bad);
      ADD_FAILURE() << key << " = " << value << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("[vslam] " + key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
