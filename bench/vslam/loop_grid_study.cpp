// Study tool (not a benchmark): what loop closing does for an occupancy grid built from the tracker's
// poses, on the paper room with rendered frames (tests/vslam/paper_room_atlas.h).
//   loop_grid_study [route=centre|corridor|south] [KEY=VALUE ...]   ([vslam] options, e.g. loop_closing=true)
// centre: around the centre table in the aisles and back past the start (test_vslam_loop_closing);
// corridor: the corridor loop 0.8 m from the walls (test_vslam_atlas) and on along its first leg;
// south: the south half of the room (the south corridor, the aisle y = -1.5) and on past the start.
// The frames are tracked once; then rendered again (same pose and index: the same frame) and put
// into three grids: at the true camera pose, at the pose the tracker gave at that frame (what
// `lightnav map` does), and at the frame's keyframe anchor after the drive
// (Tracker::keyframePose(FrameResult::reference_keyframe) * T_kc: where the loop-corrected map puts
// it). Prints the keyframe errors and each grid's IoU and rectangle errors (mapping/map_evaluation.h).
#include <cstdio>
#include <string>

#include "lightnav/common/config.h"
#include "lightnav/mapping/grid_builder.h"
#include "lightnav/mapping/map_evaluation.h"
#include "lightnav/mapping/mapping_options.h"
#include "lightnav/mapping/obstacle_extraction.h"
#include "paper_room_atlas.h"

using namespace lightnav;

namespace {

void evaluate(const char* what, mapping::GridBuilder& grid, const world::Scenario& s, const mapping::MappingOptions& o) {
  const mapping::OccupancyGrid g = grid.grid();
  const mapping::MapExtent room{-s.room.size_x / 2, s.room.size_x / 2, -s.room.size_y / 2, s.room.size_y / 2};
  const auto found = mapping::extractObstacles(g, o.extraction, room);
  const mapping::MapEvaluation e = mapping::evaluateMap(g, found, s, o.extraction.wall_margin);
  std::printf("%-28s IoU %.3f, %zu rectangles, max centre error %.3f m, max size error %.3f m\n", what, e.occupied_iou,
              found.size(), e.max_centre_error_m, e.max_size_error_m);
}

}  // namespace

int main(int argc, char** argv) {
  std::string routeName = "centre";
  Config cfg;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto eq = a.find('=');
    const std::string k = a.substr(0, eq), val = eq == std::string::npos ? "" : a.substr(eq + 1);
    if (k == "route") routeName = val;
    else cfg.set("vslam", k, val);
  }
  const double o = 4.2;
  std::vector<paper_room::Waypoint> wps = {{-1.5, -1.5, false}, {1.5, -1.5, false}, {1.5, 1.5, false},
                                           {-1.5, 1.5, false},  {-1.5, -1.5, false}, {0.5, -1.5, false}};
  if (routeName == "corridor") wps = {{-o, -o, false}, {o, -o, false}, {o, o, false}, {-o, o, false}, {-o, -o, false}, {0, -o, false}};
  if (routeName == "south") wps = {{-o, -o, false}, {o, -o, false}, {o, -1.5, false}, {-o, -1.5, false}, {-o, -o, false}, {0, -o, false}};
  const std::vector<Pose2> route = paper_room::routePoses(wps, 0.0, 0.4, 0.8, 15.0);
  const world::Scenario s = paper_room::scenario();
  render::Renderer renderer(s, render::RenderOptions{});
  const vslam::TrackerOptions topt = vslam::TrackerOptions::load(cfg);
  const vslam::RgbdCamera cam = vslam::cameraFor(renderer.intrinsics());
  std::unique_ptr<vslam::Tracker> tracker;
  render::RgbdFrame f;
  std::vector<vslam::FrameResult> results;
  std::vector<Eigen::Isometry3d> truth;
  for (std::size_t k = 0; k < route.size(); ++k) {
    renderer.render(route[k], double(k) / 15.0, k, f);
    const Eigen::Isometry3d T = vslam::opticalPoseInWorld(f.sensor_in_world);
    if (!tracker) tracker = std::make_unique<vslam::Tracker>(cam, topt, 1, T);
    results.push_back(tracker->track(vslam::inputFromFrame(f)));
    truth.push_back(T);
    const vslam::FrameResult& r = results.back();
    if (r.loop_detected)
      std::printf("frame %zu: loop candidate%s, position error %.3f m\n", k,
                  r.loop_closed ? (" closed with keyframe " + std::to_string(r.loop_keyframe)).c_str() : "",
                  (r.T_wc.translation() - T.translation()).norm());
  }
  const vslam::TrackerStats st = tracker->stats();
  double kfSum = 0, kfMax = 0;
  int kfN = 0;
  for (const vslam::StampedPose& kp : tracker->atlas().keyframePoses()) {
    const double e = (kp.T_wc.translation() - truth[std::size_t(std::lround(kp.t * 15.0))].translation()).norm();
    kfSum += e * e, kfMax = std::max(kfMax, e), ++kfN;
  }
  std::printf("%s: %zu frames, %zu keyframes, loops detected %zu, closed %zu (%.0f ms in the loop step); keyframe error RMS %.3f m, max %.3f m\n",
              routeName.c_str(), route.size(), st.keyframes, st.loops_detected, st.loop_closures, st.loop_ms_total,
              std::sqrt(kfSum / std::max(kfN, 1)), kfMax);
  const mapping::MappingOptions mo = mapping::MappingOptions::fromConfig(Config());
  const mapping::MapExtent extent{-s.room.size_x / 2 - 0.2, s.room.size_x / 2 + 0.2, -s.room.size_y / 2 - 0.2, s.room.size_y / 2 + 0.2};
  mapping::GridBuilder atTruth(extent, mo.grid), online(extent, mo.grid), anchored(extent, mo.grid);
  double onlineMax = 0, anchoredMax = 0;
  for (std::size_t k = 0; k < route.size(); ++k) {
    const vslam::FrameResult& r = results[k];
    if (r.state != vslam::TrackingState::Ok || r.reference_keyframe < 0) continue;
    renderer.render(route[k], double(k) / 15.0, k, f);
    const Eigen::Isometry3d corrected = tracker->keyframePose(r.reference_keyframe) * r.T_kc;
    onlineMax = std::max(onlineMax, (r.T_wc.translation() - truth[k].translation()).norm());
    anchoredMax = std::max(anchoredMax, (corrected.translation() - truth[k].translation()).norm());
    atTruth.insert(f, f.sensor_in_world);
    online.insert(f, vslam::sensorPoseOfOptical(r.T_wc));
    anchored.insert(f, vslam::sensorPoseOfOptical(corrected));
  }
  std::printf("frame position error: max %.3f m online, %.3f m at the keyframe anchors\n", onlineMax, anchoredMax);
  evaluate("grid at the true poses:", atTruth, s, mo);
  evaluate("grid at the online poses:", online, s, mo);
  evaluate("grid at the anchored poses:", anchored, s, mo);
  return 0;
}
