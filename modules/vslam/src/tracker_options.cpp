#include "lightnav/vslam/tracker_options.h"

namespace lightnav::vslam {

TrackerOptions::TrackerOptions() {
  frame_match.radius_scale = extractor.scale;
  map_match.ring = 1;
  map_match.radius = 4.0;
  map_match.ratio = 0.8;
  map_match.direction_check = false;
  map_match.radius_scale = extractor.scale;
}

TrackerOptions TrackerOptions::load(const Config& config) {
  ConfigSection s = config.section("vslam");
  return loadFrom(s);
}

TrackerOptions TrackerOptions::loadFrom(ConfigSection& s) {
  TrackerOptions o;
  const auto pos = NumberRule::positiveValue();
  ExtractorOptions& e = o.extractor;
  e.features = int(s.integer("features", e.features, 50, 20000));
  e.levels = int(s.integer("levels", e.levels, 1, 12));
  e.scale = s.number("scale", e.scale, NumberRule::between(1.05, 2.0));
  e.fast_threshold = int(s.integer("fast_threshold", e.fast_threshold, 1, 100));
  e.oversample = s.number("oversample", e.oversample, NumberRule::between(1.0, 5.0));
  e.cell_size = s.number("cell_size", e.cell_size, NumberRule::between(4, 320));
  e.min_depth = s.number("min_depth", e.min_depth, NumberRule::atLeast(0));
  e.max_depth = s.number("max_depth", e.max_depth, pos);
  if (e.max_depth <= e.min_depth) s.fail("max_depth", "must be larger than min_depth");
  e.depth_edge = s.number("depth_edge", e.depth_edge, NumberRule::between(0, 1));

  MatchOptions& f = o.frame_match;
  f.ring = int(s.integer("match_ring", f.ring, 0, 10));
  f.radius = s.number("match_radius", f.radius, NumberRule::atLeast(0));
  f.max_distance = int(s.integer("match_max_distance", f.max_distance, 1, 256));
  f.ratio = s.number("match_ratio", f.ratio, NumberRule::between(0.1, 1.0));
  f.mutual = s.flag("match_mutual", f.mutual);
  f.direction_check = s.flag("direction_check", f.direction_check);
  f.max_direction_angle_deg = s.number("direction_max_angle_deg", f.max_direction_angle_deg, NumberRule::between(1, 180));
  f.min_flow_px = s.number("direction_min_flow", f.min_flow_px, NumberRule::atLeast(0));
  f.radius_scale = e.scale;
  o.frame_match_min = int(s.integer("frame_match_min", o.frame_match_min, 0, 10000));
  o.direction_max_rejected = s.number("direction_max_rejected", o.direction_max_rejected, NumberRule::between(0, 1));
  o.temporary_points = s.flag("temporary_points", o.temporary_points);
  o.rate_extrapolation = s.flag("rate_extrapolation", o.rate_extrapolation);
  o.depth_timing = s.flag("depth_timing", o.depth_timing);

  MatchOptions& m = o.map_match;
  m.radius = s.number("map_match_radius", m.radius, pos);
  m.ratio = s.number("map_match_ratio", m.ratio, NumberRule::between(0.1, 1.0));
  m.max_distance = f.max_distance;
  m.mutual = f.mutual;
  m.radius_scale = e.scale;
  o.local_keyframes = int(s.integer("local_keyframes", o.local_keyframes, 1, 1000));

  o.epipolar_culling = s.flag("epipolar_culling", o.epipolar_culling);
  o.epipolar_threshold = s.number("epipolar_threshold", o.epipolar_threshold, pos);
  FlowOptions& l = o.flow;
  l.max_points = int(s.integer("lk_points", l.max_points, 8, 10000));
  l.window = int(s.integer("lk_window", l.window, 3, 61));
  if (l.window % 2 == 0) s.fail("lk_window", std::to_string(l.window) + " is even (expected an odd window size)");
  l.levels = int(s.integer("lk_levels", l.levels, 0, 6));
  l.iterations = int(s.integer("lk_iterations", l.iterations, 1, 100));
  l.max_error = s.number("lk_max_error", l.max_error, pos);
  l.ransac_threshold = s.number("ransac_threshold", l.ransac_threshold, pos);
  l.ransac_confidence = s.number("ransac_confidence", l.ransac_confidence, NumberRule::between(0.5, 0.9999));
  l.ransac_iterations = int(s.integer("ransac_iterations", l.ransac_iterations, 10, 100000));
  l.min_pairs = int(s.integer("lk_min_pairs", l.min_pairs, 8, 10000));

  o.pose.rounds = int(s.integer("ba_rounds", o.pose.rounds, 1, 20));
  o.pose.iterations = int(s.integer("ba_iterations", o.pose.iterations, 1, 100));
  o.pose.huber = s.flag("huber", o.pose.huber);
  o.min_inliers = int(s.integer("min_inliers", o.min_inliers, 3, 10000));
  o.min_features = int(s.integer("min_features", o.min_features, 3, 10000));
  o.min_depth_features = int(s.integer("min_depth_features", o.min_depth_features, 0, 10000));

  o.close_depth = s.number("close_depth", o.close_depth, pos);
  o.keyframe_ratio = s.number("keyframe_ratio", o.keyframe_ratio, NumberRule::between(0.0, 1.0));
  o.keyframe_max_frames = int(s.integer("keyframe_max_frames", o.keyframe_max_frames, 1, 100000));
  o.keyframe_min_frames = int(s.integer("keyframe_min_frames", o.keyframe_min_frames, 0, 100000));
  o.keyframe_min_observations = int(s.integer("keyframe_min_observations", o.keyframe_min_observations, 1, 100));
  o.keyframe_close_tracked = int(s.integer("keyframe_close_tracked", o.keyframe_close_tracked, 0, 100000));
  o.keyframe_close_untracked = int(s.integer("keyframe_close_untracked", o.keyframe_close_untracked, 0, 100000));
  o.keyframe_min_tracked = int(s.integer("keyframe_min_tracked", o.keyframe_min_tracked, 0, 100000));
  o.keyframe_max_angle_deg = s.number("keyframe_max_angle_deg", o.keyframe_max_angle_deg, NumberRule::between(0, 180));
  o.new_points_min = int(s.integer("new_points_min", o.new_points_min, 0, 100000));

  o.local_ba = s.flag("local_ba", o.local_ba);
  o.local_ba_keyframes = int(s.integer("local_ba_keyframes", o.local_ba_keyframes, 1, 1000));
  o.local_ba_iterations = int(s.integer("local_ba_iterations", o.local_ba_iterations, 1, 100));
  o.map_point_culling = s.flag("map_point_culling", o.map_point_culling);
  o.keyframe_culling = s.flag("keyframe_culling", o.keyframe_culling);
  o.keyframe_culling_redundancy = s.number("keyframe_culling_redundancy", o.keyframe_culling_redundancy, NumberRule::between(0.0, 1.0));
  o.keyframe_culling_observers = int(s.integer("keyframe_culling_observers", o.keyframe_culling_observers, 1, 100));
  o.compact_points = s.flag("compact_points", o.compact_points);
  o.max_jump_rate = s.number("max_jump_rate", o.max_jump_rate, NumberRule::atLeast(0));
  o.max_jump_rate_deg = s.number("max_jump_rate_deg", o.max_jump_rate_deg, NumberRule::atLeast(0));
  o.lost_reset_frames = int(s.integer("lost_reset_frames", o.lost_reset_frames, 1, 100000));
  RelocalizationOptions& r = o.reloc;
  r.vocabulary = int(s.integer("reloc_vocabulary", r.vocabulary, 16, 65536));
  r.candidates = int(s.integer("reloc_candidates", r.candidates, 1, 1000));
  r.covisible = int(s.integer("reloc_covisible", r.covisible, 0, 100));
  r.max_distance = int(s.integer("reloc_max_distance", r.max_distance, 1, 256));
  r.ratio = s.number("reloc_ratio", r.ratio, NumberRule::between(0.1, 1.0));
  r.ransac_iterations = int(s.integer("reloc_ransac_iterations", r.ransac_iterations, 1, 100000));
  r.min_inliers = int(s.integer("reloc_min_inliers", r.min_inliers, 6, 10000));
  r.min_spread = s.number("reloc_min_spread", r.min_spread, NumberRule::between(0.0, 10.0));
  r.max_see_through = s.number("reloc_max_see_through", r.max_see_through, NumberRule::between(0.0, 1.0));
  LoopClosingOptions& c = o.loop;
  c.enabled = s.flag("loop_closing", c.enabled);
  c.min_gap = int(s.integer("loop_min_gap", c.min_gap, 1, 100000));
  c.candidates = int(s.integer("loop_candidates", c.candidates, 1, 100));
  c.min_inliers = int(s.integer("loop_min_inliers", c.min_inliers, 6, 10000));
  c.consistency_window = int(s.integer("loop_consistency_window", c.consistency_window, 1, 100));
  c.consistency_distance = s.number("loop_consistency_distance", c.consistency_distance, pos);
  c.consistency_angle_deg = s.number("loop_consistency_angle_deg", c.consistency_angle_deg, NumberRule::between(0.01, 180));
  c.max_correction = s.number("loop_max_correction", c.max_correction, NumberRule::atLeast(0));
  c.max_drift_rate = s.number("loop_max_drift_rate", c.max_drift_rate, NumberRule::atLeast(0));
  c.max_correction_deg = s.number("loop_max_correction_deg", c.max_correction_deg, NumberRule::between(0, 180));
  c.max_drift_rate_deg = s.number("loop_max_drift_rate_deg", c.max_drift_rate_deg, NumberRule::atLeast(0));
  c.edge_min_shared = int(s.integer("loop_edge_min_shared", c.edge_min_shared, 1, 100000));
  c.loop_edge_weight = s.number("loop_edge_weight", c.loop_edge_weight, pos);
  c.pose_graph_iterations = int(s.integer("loop_pose_graph_iterations", c.pose_graph_iterations, 1, 1000));
  c.full_ba = s.flag("loop_full_ba", c.full_ba);
  c.revisit_pass = s.flag("loop_revisit_pass", c.revisit_pass);
  s.rejectUnreadKeys();
  return o;
}

}  // namespace lightnav::vslam
