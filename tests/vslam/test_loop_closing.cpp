// Loop closing in the tracker's mapping (docs/tracker.md "Loop closing"), on the paper room with
// rendered frames (tests/vslam/paper_room_atlas.h: true poses rendered, the tracker estimating its own
// from the known first pose): a closed drive around the centre table is detected as a loop and its
// correction brings the keyframes nearer the truth than the same drive without loop closing; along
// the part of the drive that never comes back no loop is detected; the revisit pass after the drive
// closes the same loop on the map tracked without loop closing and leaves an open drive alone; the
// [vslam] loop keys are read and validated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "lightnav/common/error.h"
#include "paper_room_atlas.h"
#include "sanitizers.h"

namespace {

using namespace lightnav;
using namespace lightnav::vslam;

TrackerOptions loopOptions(bool on) {
  TrackerOptions o;
  o.loop.enabled = on;
  return o;
}

// Keyframe position errors against the truth at their frame times: (RMS, max).
std::pair<double, double> keyframeErrors(const paper_room::MappingRun& run) {
  double sum = 0, worst = 0;
  int n = 0;
  for (const StampedPose& k : run.atlas.keyframePoses()) {
    const std::size_t f = std::size_t(std::lround(k.t * 15.0));
    const double e = (k.T_wc.translation() - run.truth[f].T_wc.translation()).norm();
    sum += e * e, worst = std::max(worst, e), ++n;
  }
  return {std::sqrt(sum / std::max(n, 1)), worst};
}

// RMS position error of poses against the truth, frame by frame.
double rmsError(const std::vector<StampedPose>& poses, const std::vector<StampedPose>& truth) {
  double sum = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) sum += (poses[k].T_wc.translation() - truth[k].T_wc.translation()).squaredNorm();
  return std::sqrt(sum / double(std::max<std::size_t>(poses.size(), 1)));
}

// Around the centre table in the aisles (x, y = +-1.5), back past the start: 14 m.
std::vector<Pose2> closedDrive() {
  return paper_room::routePoses({{-1.5, -1.5, false}, {1.5, -1.5, false}, {1.5, 1.5, false}, {-1.5, 1.5, false},
                                 {-1.5, -1.5, false}, {0.5, -1.5, false}},
                                0.0, 0.4, 0.8, 15.0);
}

struct Shared {
  world::Scenario scenario = paper_room::scenario();
  render::Renderer renderer{scenario, render::RenderOptions{}};
  paper_room::MappingRun off, on;
  Shared() {
    off = paper_room::mapRoom(renderer, closedDrive(), 1, false, loopOptions(false));
    on = paper_room::mapRoom(renderer, closedDrive(), 1, false, loopOptions(true));
  }
};
Shared& shared() {
  static Shared s;
  return s;
}

TEST(LoopClosing, ClosedDriveIsDetectedAndCorrected) {
  const Shared& s = shared();
  const auto [offRms, offMax] = keyframeErrors(s.off);
  const auto [onRms, onMax] = keyframeErrors(s.on);
  std::printf("closed drive: %d frames, %zu keyframes; loops detected %zu, closed %zu (first at frame %zu)\n", s.on.frames,
              s.on.atlas.keyframeCount(), s.on.stats.loops_detected, s.on.stats.loop_closures,
              s.on.loop_frames.empty() ? std::size_t(0) : s.on.loop_frames.front());
  std::printf("keyframe position error: off RMS %.4f max %.4f m, on RMS %.4f max %.4f m\n", offRms, offMax, onRms, onMax);
  EXPECT_EQ(s.off.stats.loop_closures, 0u);
  EXPECT_EQ(s.on.lost, 0);
  ASSERT_GE(s.on.stats.loop_closures, 1u);
  // No false loop: until the drive comes back within 1 m of its start (60 keyframes, more than
  // loop_min_gap, along places it never passed before) no loop is closed. (One keyframe at the
  // second corner, frame 291, finds a candidate that the next keyframes do not confirm: the
  // consistency check is what keeps it out.)
  const std::vector<Pose2> route = closedDrive();
  std::size_t back = 0;
  for (std::size_t k = 0; k < route.size() && !back; ++k)
    if (k > 150 && std::hypot(route[k].x - route[0].x, route[k].y - route[0].y) < 1.0) back = k;
  std::printf("back within 1 m of the start at frame %zu; detections at frames", back);
  for (std::size_t f : s.on.detection_frames) std::printf(" %zu", f);
  std::printf("\n");
  for (std::size_t f : s.on.loop_frames) EXPECT_GE(f, back);
  // The frames' keyframe anchors follow the correction: where the corrected map puts every frame
  // (what a grid built after the drive would use), against the poses reported at the time.
  const double onlineRms = rmsError(s.on.estimate, s.on.truth), anchoredRms = rmsError(s.on.anchored, s.on.truth);
  const double offAnchoredRms = rmsError(s.off.anchored, s.off.truth);
  std::printf("frame position error RMS: online %.4f m, at the anchors %.4f m (off: %.4f m at the anchors)\n", onlineRms,
              anchoredRms, offAnchoredRms);
  EXPECT_LT(anchoredRms, 0.7 * onlineRms);
  EXPECT_LT(anchoredRms, 0.7 * offAnchoredRms);
  // The correction: measured RMS 0.035 -> 0.018 m, max 0.056 -> 0.032 m (with the rendered camera's
  // disparity residual; with u_R the drive drifted more: RMS 0.064 -> 0.028 m, max 0.132 -> 0.047 m).
  EXPECT_LT(onRms, 0.6 * offRms);
  EXPECT_LT(onMax, 0.7 * offMax);
  EXPECT_LT(onMax, 0.045);
}

// A car's loop counter-clockwise around the rectangle x, y = +-hx, +-hy from (-hx, -hy) heading +x: straight
// legs at 0.4 m/s joined by quarter arcs of radius r (0.8 rad/s at r = 0.5 m), `laps` times round
// (a fraction ends on the first leg), 15 frames per second. Unlike routePoses' stop-and-turn, the
// speeds change smoothly, as a car's do.
std::vector<Pose2> roundedLoop(double hx, double hy, double r, double laps) {
  const double v = 0.4, ds = v / 15.0;
  const double sx = 2 * (hx - r), sy = 2 * (hy - r), arc = 0.5 * kPi * r;
  const double lap = 2 * sx + 2 * sy + 4 * arc;
  std::vector<Pose2> out;
  for (double s = 0; s <= laps * lap + 1e-9; s += ds) {
    double u = std::fmod(s, lap);
    // Legs in order: bottom (+x), arc, right (+y), arc, top (-x), arc, left (-y), arc; start at the
    // bottom leg's start (-hx + r, -hy).
    Vec2 p{-hx + r, -hy};
    double yaw = 0;
    const double legs[4] = {sx, sy, sx, sy};
    Vec2 corner_centres[4] = {{hx - r, -hy + r}, {hx - r, hy - r}, {-hx + r, hy - r}, {-hx + r, -hy + r}};
    for (int i = 0; i < 4; ++i) {
      const Vec2 dir{std::cos(yaw), std::sin(yaw)};
      if (u <= legs[i]) {
        p = p + dir * u;
        u = -1;
        break;
      }
      u -= legs[i];
      p = p + dir * legs[i];
      if (u <= arc) {
        const double a = u / r, start = yaw - kPi / 2;
        p = corner_centres[i] + Vec2{r * std::cos(start + a), r * std::sin(start + a)};
        yaw += a;
        u = -1;
        break;
      }
      u -= arc;
      yaw += kPi / 2;
      p = corner_centres[i] + Vec2{r * std::cos(yaw - kPi / 2), r * std::sin(yaw - kPi / 2)};
    }
    out.push_back({p.x, p.y, yaw});
  }
  return out;
}

// The same in a room lightnav was not tuned on (tests/data/scenarios/loop_room.ini: other sizes,
// shapes, a turned table, another decoration seed), on a car's loop with rounded corners: closing
// the loop brings the map (keyframes, and every frame at its keyframe anchor) nearer the truth than
// the same drive without loop closing. The drift without it stays bounded: with keyframe_min_tracked
// = 0 the tracker ran on a few dozen points facing the far walls and ended 1 m off. Measured: keyframes
// RMS 2.80 -> 2.27 cm, max 6.3 -> 5.8 cm, frames at their anchors RMS 3.02 -> 2.24 cm (before the
// keyframe angle rule, which took drift out of the corners' turns, the drive without loop closing
// ended at a 13 cm max).
TEST(LoopClosing, AClosedLoopInAnotherRoomLowersTheMapError) {
  LIGHTNAV_SKIP_UNDER_ASAN("two drives of the loop closing ClosedDriveIsDetectedAndCorrected runs");
  const world::Scenario room = world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/tests/data/scenarios/loop_room.ini");
  render::Renderer renderer{room, render::RenderOptions{}};
  const std::vector<Pose2> loop = roundedLoop(2.0, 1.8, 0.5, 1.25);
  const paper_room::MappingRun off = paper_room::mapRoom(renderer, loop, 1, false, loopOptions(false));
  const paper_room::MappingRun on = paper_room::mapRoom(renderer, loop, 1, false, loopOptions(true));
  const auto [offRms, offMax] = keyframeErrors(off);
  const auto [onRms, onMax] = keyframeErrors(on);
  const double offAnchored = rmsError(off.anchored, off.truth), onAnchored = rmsError(on.anchored, on.truth);
  std::printf("loop room: %d frames, %d / %d lost, loops closed %zu; keyframes RMS %.4f -> %.4f m, max %.4f -> %.4f m; "
              "frames at their anchors RMS %.4f -> %.4f m\n",
              on.frames, off.lost, on.lost, on.stats.loop_closures, offRms, onRms, offMax, onMax, offAnchored, onAnchored);
  EXPECT_EQ(off.lost, 0);
  EXPECT_EQ(on.lost, 0);
  ASSERT_GE(on.stats.loop_closures, 1u);
  EXPECT_LT(offMax, 0.3);
  EXPECT_LT(onMax, 0.06);
  EXPECT_LT(onRms, 0.9 * offRms);
  EXPECT_LT(onAnchored, 0.8 * offAnchored);
}

// Dropping the bad points from the map's storage (compact_points) renumbers every point id the
// tracker holds: the loop room's drive with loop closing (culled points, fused duplicates, a
// pending loop detection's matches) gives the same poses, bit for bit, with fewer points stored.
TEST(LoopClosing, DroppingBadPointsChangesNothingButTheStorage) {
  LIGHTNAV_SKIP_UNDER_ASAN("two drives of the loop closing ClosedDriveIsDetectedAndCorrected runs");
  const world::Scenario room = world::loadScenario(std::string(LIGHTNAV_SOURCE_DIR) + "/tests/data/scenarios/loop_room.ini");
  render::Renderer renderer{room, render::RenderOptions{}};
  const std::vector<Pose2> loop = roundedLoop(2.0, 1.8, 0.5, 1.25);
  TrackerOptions keepAll = loopOptions(true);
  keepAll.compact_points = false;
  const paper_room::MappingRun compacted = paper_room::mapRoom(renderer, loop, 1, false, loopOptions(true));
  const paper_room::MappingRun kept = paper_room::mapRoom(renderer, loop, 1, false, keepAll);
  std::printf("loop room: %zu bad points dropped from storage, %zu map points, %zu loop closures\n",
              compacted.stats.bad_points_dropped, compacted.atlas.pointCount(), compacted.stats.loop_closures);
  EXPECT_GT(compacted.stats.bad_points_dropped, 0u);
  EXPECT_EQ(kept.stats.bad_points_dropped, 0u);
  EXPECT_GE(compacted.stats.loop_closures, 1u);
  ASSERT_EQ(compacted.estimate.size(), kept.estimate.size());
  for (std::size_t k = 0; k < kept.estimate.size(); ++k) {
    ASSERT_TRUE(compacted.estimate[k].T_wc.matrix() == kept.estimate[k].T_wc.matrix()) << "frame " << k;
    ASSERT_TRUE(compacted.anchored[k].T_wc.matrix() == kept.anchored[k].T_wc.matrix()) << "frame " << k;
  }
  EXPECT_EQ(compacted.atlas.pointCount(), kept.atlas.pointCount());
  EXPECT_TRUE(compacted.atlas.pointPositions() == kept.atlas.pointPositions());
}

// The revisit pass after the drive (Atlas::closeRevisits) closes the same loop on the map tracked
// without loop closing: the keyframes come nearer the truth, and points are fused.
TEST(LoopClosing, RevisitPassClosesTheLoopAfterTheDrive) {
  const Shared& s = shared();
  paper_room::MappingRun run = s.off;
  const auto [beforeRms, beforeMax] = keyframeErrors(run);
  const RevisitReport r = run.atlas.closeRevisits(loopOptions(false));
  run.atlas.globalBundleAdjustment();
  const auto [afterRms, afterMax] = keyframeErrors(run);
  std::printf("revisit pass: %d keyframes checked, %d detections, %d confirmed, %d points fused, graph cost %.2f -> %.2f, %.0f ms\n",
              r.keyframes_checked, r.detections, r.confirmed, r.fused, r.graph_cost_before, r.graph_cost_after, r.ms);
  std::printf("keyframe position error: before RMS %.4f max %.4f m, after RMS %.4f max %.4f m\n", beforeRms, beforeMax, afterRms,
              afterMax);
  EXPECT_EQ(r.keyframes_checked, int(s.off.atlas.keyframeCount()));
  EXPECT_GE(r.confirmed, 2);
  EXPECT_GT(r.fused, 0);
  EXPECT_TRUE(r.corrected);
  EXPECT_LT(afterRms, 0.7 * beforeRms);
  EXPECT_LT(afterMax, 0.7 * beforeMax);
}

// Along the part of the drive that never comes back the pass finds nothing to close and leaves the
// map as it was.
TEST(LoopClosing, RevisitPassLeavesAnOpenDriveAlone) {
  Shared& s = shared();
  std::vector<Pose2> open = closedDrive();
  open.resize(300);  // to the second corner
  paper_room::MappingRun run = paper_room::mapRoom(s.renderer, open, 1, false, loopOptions(false));
  const auto before = run.atlas.keyframePoses();
  const RevisitReport r = run.atlas.closeRevisits(loopOptions(false));
  EXPECT_EQ(r.confirmed, 0);
  EXPECT_FALSE(r.corrected);
  const auto after = run.atlas.keyframePoses();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t k = 0; k < after.size(); ++k) EXPECT_TRUE(after[k].T_wc.isApprox(before[k].T_wc, 1e-12)) << k;
}

TEST(LoopClosing, OptionsAreReadAndValidated) {
  Config ok;
  ok.set("vslam", "loop_closing", "true");
  ok.set("vslam", "loop_min_gap", "12");
  ok.set("vslam", "loop_min_inliers", "80");
  ok.set("vslam", "loop_consistency_distance", "0.1");
  ok.set("vslam", "loop_full_ba", "false");
  ok.set("vslam", "loop_revisit_pass", "true");
  const TrackerOptions o = TrackerOptions::load(ok);
  EXPECT_TRUE(o.loop.enabled);
  EXPECT_EQ(o.loop.min_gap, 12);
  EXPECT_EQ(o.loop.min_inliers, 80);
  EXPECT_EQ(o.loop.consistency_distance, 0.1);
  EXPECT_FALSE(o.loop.full_ba);
  EXPECT_TRUE(o.loop.revisit_pass);
  EXPECT_FALSE(TrackerOptions::load(Config()).loop.revisit_pass);
  EXPECT_FALSE(TrackerOptions::load(Config()).loop.enabled);
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"loop_closing", "maybe"}, {"loop_min_gap", "0"}, {"loop_candidates", "0"}, {"loop_min_inliers", "3"},
           {"loop_consistency_window", "0"}, {"loop_consistency_distance", "-1"}, {"loop_consistency_angle_deg", "200"},
           {"loop_edge_min_shared", "0"}, {"loop_edge_weight", "0"}, {"loop_pose_graph_iterations", "x"},
           {"loop_full_ba", "2"}, {"loop_revisit_pass", "often"}}) {
    Config bad;
    bad.set("vslam", key, value);
    try {
      TrackerOptions::load(bad);
      ADD_FAILURE() << key << " = " << value << " accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("[vslam] " + key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
