#include "lightnav/report/map_outputs.h"

#include "lightnav/common/atomic_file.h"
#include "lightnav/common/csv_writer.h"
#include "lightnav/common/json_writer.h"
#include "lightnav/mapping/circle_cover.h"
#include "lightnav/mapping/costmap.h"
#include "lightnav/mapping/costmap_image.h"
#include "lightnav/mapping/grid_files.h"
#include "lightnav/report/run_outputs.h"
#include "lightnav/report/top_view.h"
#include "lightnav/vslam/atlas.h"

namespace lightnav::report {
namespace {

std::string mapPng(const world::Scenario& s, const studies::MappingDriveResult& r,
                   const std::vector<mapping::ExtractedObstacle>& found) {
  TopView view(s);
  view.drawTitle(s.name + "  mapping drive  " + r.reason);
  view.drawObstacles(s);
  std::vector<Circle> circles;
  for (const auto& o : found) circles.push_back(mapping::enclosingCircle(o.rect));
  view.drawCircles(circles, {230, 140, 40}, "mapped obstacle's enclosing circle");
  std::vector<Vec2> truth, estimate;
  for (const auto& p : r.trajectory) {
    truth.push_back(p.pose.position());
    estimate.push_back(p.estimate.position());
  }
  view.drawPath(truth, {200, 30, 30}, 3, "driven (truth)");
  view.drawPath(estimate, {40, 90, 220}, 1, "tracker's estimate");
  for (const Vec2& w : r.route) view.drawMarker(w, {170, 0, 170}, "");
  return view.encodePng();
}

}  // namespace

std::string mapMetricsJson(const world::Scenario& s, const studies::MappingDriveResult& r,
                           const std::vector<mapping::ExtractedObstacle>& found, const mapping::MapEvaluation& e) {
  JsonObject j;
  j.add("scenario", s.name)
      .add("seed", (long long)s.seed)
      .add("reason", r.reason)
      .add("strategy", r.strategy)
      .add("exploration_end", r.exploration_end)
      .add("goals_reached", r.goals_reached)
      .add("goals_given_up", r.goals_given_up)
      .add("revisits", r.revisits)
      .add("frontier_left_m", r.frontier_left_m)
      .add("waypoints", (long long)r.route.size())
      .add("waypoints_reached", r.waypoints_reached)
      .add("waypoints_skipped", r.waypoints_skipped)
      .add("collisions", r.collisions)
      .add("min_clearance_m", r.min_clearance_m)
      .add("path_length_m", r.path_length_m)
      .add("frames", (long long)r.frames)
      .add("lost_frames", (long long)r.lost_frames)
      .add("frames_mapped", (long long)r.frames_mapped)
      .add("kept_scan_mb", double(r.kept_scan_bytes) / 1e6)
      .add("ate_rmse_m", r.ate_rmse_m)
      .add("map_ate_rmse_m", r.map_ate_rmse_m)
      .add("max_pose_error_m", r.max_pose_error_m)
      .add("grid_width", r.grid.width)
      .add("grid_height", r.grid.height)
      .add("grid_resolution_m", r.grid.resolution)
      .add("obstacles_found", (long long)found.size())
      .add("occupied_iou", e.occupied_iou)
      .add("coverage", e.coverage)
      .add("max_centre_error_m", e.max_centre_error_m)
      .add("max_size_error_m", e.max_size_error_m)
      .add("stop_check_cycles", (long long)r.stop_check_cycles)
      .add("loops_detected", (long long)r.loops_detected)
      .add("loop_closures", (long long)r.loop_closures)
      .add("revisit_detections", (long long)r.revisit_detections)
      .add("revisit_loops", (long long)r.revisit_loops)
      .add("revisit_points_fused", (long long)r.revisit_points_fused)
      .add("atlas_keyframes", (long long)r.atlas_keyframes)
      .add("atlas_keyframes_culled", (long long)r.atlas_keyframes_culled)
      .add("atlas_points", (long long)r.atlas_points)
      .add("full_ba_cost_before", r.ba_cost_before)
      .add("full_ba_cost_after", r.ba_cost_after)
      .add("sim_time_s", r.sim_time_s)
      .add("wall_time_s", r.wall_time_s)
      .add("real_time_factor", r.real_time_factor);
  return j.str();
}

std::string obstaclesCsv(const std::vector<mapping::ExtractedObstacle>& found, const mapping::CircleCoverOptions& cover) {
  CsvTable t({"obstacle", "center_x", "center_y", "length", "width", "yaw_deg", "cells", "circle", "circle_x",
              "circle_y", "circle_r"});
  for (std::size_t i = 0; i < found.size(); ++i) {
    const auto& o = found[i];
    const auto circles = mapping::coverCircles(o.rect, cover);
    for (std::size_t k = 0; k < circles.size(); ++k)
      t.row()
          .cell(double(i))
          .cell(o.rect.center.x)
          .cell(o.rect.center.y)
          .cell(o.rect.length)
          .cell(o.rect.width)
          .cell(rad2deg(o.rect.yaw))
          .cell(double(o.cells))
          .cell(double(k))
          .cell(circles[k].center.x)
          .cell(circles[k].center.y)
          .cell(circles[k].radius);
  }
  return t.str();
}

MapResult evaluateMapDrive(const world::Scenario& s, const studies::MappingDriveResult& r,
                           const mapping::MappingOptions& options) {
  MapResult m;
  m.found = mapping::extractObstacles(r.grid, options.extraction, studies::roomExtent(s, 0));
  m.evaluation = mapping::evaluateMap(r.grid, m.found, s, options.extraction.wall_margin);
  return m;
}

void writeMapOutputs(const std::string& dir, const world::Scenario& s, const studies::MappingDriveResult& r,
                     const mapping::MappingOptions& options, const MapResult& m) {
  makeDirectories(dir);
  const auto& found = m.found;
  const mapping::MapEvaluation& e = m.evaluation;
  mapping::saveGrid(dir, r.grid);
  if (r.atlas) r.atlas->save(dir);
  mapping::writeCostmapImage(joinPath(dir, "costmap.png"), mapping::inflate(r.grid, options.costmap));
  writeFileAtomically(joinPath(dir, "obstacles.csv"), obstaclesCsv(found, options.circles));
  if (r.strategy == "route") {
    CsvTable route({"waypoint", "x", "y"});
    for (std::size_t i = 0; i < r.route.size(); ++i) route.row().cell(double(i)).cell(r.route[i].x).cell(r.route[i].y);
    writeFileAtomically(joinPath(dir, "route.csv"), route.str());
  } else {
    CsvTable goals({"t", "kind", "x", "y", "yaw_deg", "gain_m", "path_cost_m", "end"});
    for (const auto& g : r.goals)
      goals.row().cell(g.t).cell(g.kind).cell(g.pose.x).cell(g.pose.y).cell(rad2deg(g.pose.theta)).cell(g.gain_m)
          .cell(g.path_cost_m).cell(g.end);
    writeFileAtomically(joinPath(dir, "goals.csv"), goals.str());
  }
  CsvTable loops({"t", "keyframe", "matched_keyframe", "correction_m", "correction_deg", "closed"});
  for (const auto& l : r.loops)
    loops.row().cell(l.t).cell(double(l.keyframe)).cell(double(l.matched_keyframe)).cell(l.correction_m)
        .cell(l.correction_deg).cell(l.closed ? 1.0 : 0.0);
  writeFileAtomically(joinPath(dir, "loops.csv"), loops.str());
  writeFileAtomically(joinPath(dir, "trajectory.csv"), trajectoryCsv(r.trajectory, true));
  writeFileAtomically(joinPath(dir, "map.png"), mapPng(s, r, found));
  writeFileAtomically(joinPath(dir, "metrics.json"), mapMetricsJson(s, r, found, e));
}

}  // namespace lightnav::report
