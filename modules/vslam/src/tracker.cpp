#include "lightnav/vslam/tracker.h"

#include <chrono>
#include <utility>

#include "lightnav/common/error.h"
#include "lightnav/common/stopwatch.h"
#include "atlas_data.h"
#include "tracker_impl.h"

namespace lightnav::vslam {

const char* toString(TrackingState s) { return s == TrackingState::Ok ? "ok" : "lost"; }

using detail::Frame;
using detail::Prediction;

Tracker::Impl::Impl(const RgbdCamera& c, const TrackerOptions& o)
    : cam(c), opt(o), extractor(c, o.extractor), flow(c, o.flow), loopCloser(c, o, levelInvSigma2(extractor, o)) {
  invSigma2 = levelInvSigma2(extractor, o);
  indexBuildAt = std::size_t(o.loop.min_gap);
}

std::vector<double> Tracker::Impl::levelInvSigma2(const FeatureExtractor& e, const TrackerOptions& o) {
  std::vector<double> v;
  for (int l = 0; l < o.extractor.levels; ++l) v.push_back(e.levelInvSigma2(l));
  return v;
}

// One frame through the stages (docs/tracker.md): predict, match against the last frame, cull by
// the epipolar geometry, optimise, then match and optimise against the local map, and decide on a
// keyframe. Frames without enough texture or depth, relocalised frames and a new map's first frame
// leave early.
FrameResult Tracker::Impl::track(const RgbdInput& in, FeatureSet features, Clock::time_point t0) {
  FrameResult res;
  res.index = std::uint64_t(frames);
  res.timestamp = in.timestamp;
  // cv::theRNG() is neither reseeded nor read: nothing the tracker calls draws from it (the RANSAC
  // of cv::findFundamentalMat seeds a local cv::RNG with a fixed value on every call; ORB and LK
  // draw nothing). The tracker's own draws come from lightnav::Random seeded by (seed, frame) or
  // (seed, keyframe): the LK pairs' order, the relocaliser's and the loop closer's samples.
  const long fid = frames++;

  Frame cur = frameOf(in, std::move(features), fid, res);
  const Prediction pred = predict(cur, in, res);
  if (res.features < opt.min_features) return lostFrame(res, pred, "no texture", t0);
  if (res.features_with_depth < opt.min_depth_features) return lostFrame(res, pred, "no depth", t0);
  if (hasAtlas && (relocalizing || lostInRow >= opt.lost_reset_frames)) return relocalizedFrame(cur, in, pred, res, t0);
  if (!initialized || lostInRow >= opt.lost_reset_frames) return newMapFrame(cur, pred, res, t0);

  // Match: the last frame's points, then the epipolar culling of those matches.
  const detail::FrameMatches fm = matchLastFrame(cur, pred.T_cw, res);
  const std::vector<char> culled = cullEpipolar(cur, fm, pred.omega, res);

  // Optimise: motion-only BA on the frame-to-frame matches (map points and temporary points).
  const detail::FrameObservations fo = frameObservations(cur, fm, culled);
  res.frame_matches = int(fo.obs.size());
  const PoseOptimizationResult po = optimizePose(cam, fo.obs, fm.T_search, opt.pose);
  if (po.inliers < std::max(10, opt.min_inliers / 2)) return lostFrame(res, pred, "too few inliers", t0);
  cur.T_cw = po.T_cw;
  Eigen::Vector3d omega = pred.omega;
  if (cam.readout > 0) {
    // The keypoints again, now with the measured rate (the temporary matches below read them).
    omega = measuredAngularRate(cur);
    correctRollingShutter(cur.features, cam, omega);
    backfillFirstKeyFrame(omega);
  }
  const detail::TemporaryMatches temporary = keepFrameInliers(cur, fo, po);

  // Match and optimise again: the local map (the covisible keyframes' points) with all matches.
  if (!trackLocalMap(cur, temporary, res)) return lostFrame(res, pred, "too few inliers", t0);
  if (implausibleJump(cur, pred.T_cw)) return lostFrame(res, pred, "implausible jump", t0);

  updateMotionModel(cur, omega);
  if (needKeyFrame(cur, res.inliers)) insertKeyFrame(cur, res);
  return trackedFrame(cur, res, t0);
}

Frame Tracker::Impl::frameOf(const RgbdInput& in, FeatureSet features, long fid, FrameResult& res) const {
  Frame f;
  f.id = fid;
  f.t = in.timestamp;
  f.features = std::move(features);
  f.points.assign(f.features.size(), -1);
  f.outlier.assign(f.features.size(), 0);
  res.features = int(f.features.size());
  res.features_with_depth = f.features.withDepth();
  return f;
}

// A frame with a pose: it becomes the last frame, the one the next is matched against.
FrameResult Tracker::Impl::trackedFrame(Frame& cur, FrameResult& res, Clock::time_point t0) {
  res.state = TrackingState::Ok;
  res.T_wc = cur.T_cw.inverse();
  lostInRow = 0;
  anchor(res);
  last = std::move(cur);
  res.ms = msSince(t0);
  return res;
}

bool Tracker::Impl::fartherThanMotion(const Eigen::Isometry3d& T_cw, const Eigen::Isometry3d& reference, double dt) const {
  const Eigen::Isometry3d D = reference * T_cw.inverse();
  const double deg = Eigen::AngleAxisd(D.linear()).angle() * 180.0 / 3.14159265358979323846;
  const double metres = (T_cw.inverse().translation() - reference.inverse().translation()).norm();
  return (opt.max_jump_rate > 0 && metres > opt.max_jump_rate * dt) || (opt.max_jump_rate_deg > 0 && deg > opt.max_jump_rate_deg * dt);
}

bool Tracker::Impl::implausibleJump(const detail::Frame& cur, const Eigen::Isometry3d& predicted) const {
  // The time since the last tracked frame; a sequence without usable stamps counts 30 Hz frames.
  double dt = cur.t - last.t;
  if (!(dt > 0)) dt = double(lostInRow + 1) / 30.0;
  return fartherThanMotion(cur.T_cw, predicted, dt);
}

// A lost frame reports the prediction; the last frame stays the reference, the motion model is
// dropped (the next frames search wider, from the last pose).
FrameResult Tracker::Impl::lostFrame(FrameResult& res, const Prediction& pred, const char* why, Clock::time_point t0) {
  res.state = TrackingState::Lost;
  res.reason = why;
  res.T_wc = pred.T_cw.inverse();
  ++lostInRow;
  haveVelocity = false;
  res.ms = msSince(t0);
  return res;
}

FrameResult Tracker::Impl::relocalizedFrame(Frame& cur, const RgbdInput& in, const Prediction& pred, FrameResult& res,
                                            Clock::time_point t0) {
  relocalizing = true;
  if (!relocalize(cur, in, res)) return lostFrame(res, pred, "relocalizing", t0);
  res.relocalized = true;
  return trackedFrame(cur, res, t0);
}

FrameResult Tracker::Impl::newMapFrame(Frame& cur, const Prediction& pred, FrameResult& res, Clock::time_point t0) {
  startMap(cur, pred.T_cw);
  lastOmega = Eigen::Vector3d::Zero();
  backfillKf = cam.readout > 0 ? 0 : -1;  // corrected once the next frame measures the angular rate
  res.initialized_map = true;
  res.keyframe = true;
  // A first map's pose is the given origin; a restarted one's is a guess (1 m^2, 1 rad^2).
  res.covariance = stats.maps_started > 1 ? Matrix6d(Matrix6d::Identity()) : Matrix6d(Matrix6d::Zero());
  return trackedFrame(cur, res, t0);
}

// Relocalisation of `cur` in the map, then the local map tracked from the pose found (as ORB-SLAM
// does: the relocaliser's matches come from one keyframe group, the local map adds the rest of the
// view and pins the pose). On success `cur` has its pose and matched points.
bool Tracker::Impl::relocalize(Frame& cur, const RgbdInput& in, FrameResult& res) {
  ++stats.reloc_attempts;
  const detail::RelocResult r =
      reloc->relocalize(map, cur.features, detail::mix(seed ^ detail::mix(std::uint64_t(cur.id) + 0x2545F491ull)), in);
  res.reloc_candidates = r.candidates_tried;
  if (!r.ok) return false;
  cur.T_cw = r.T_cw;
  cur.points = r.points;
  cur.outlier.assign(cur.features.size(), 0);
  refKf = r.keyframe;
  detail::TemporaryMatches none;
  none.kp.assign(cur.features.size(), 0);
  if (!trackLocalMap(cur, none, res)) return false;
  lastKfFrame = cur.id;
  lastKf = r.keyframe;  // the view it was found in stands for the last keyframe
  haveVelocity = false;
  lastOmega = Eigen::Vector3d::Zero();
  backfillKf = -1;
  relocalizing = false;
  ++stats.relocalizations;
  return true;
}

// FrameResult's keyframe anchor of a tracked frame's pose.
void Tracker::Impl::anchor(FrameResult& res) const {
  if (refKf < 0 || std::size_t(refKf) >= map.keyframes.size()) return;
  res.reference_keyframe = refKf;
  res.T_kc = map.keyframePose(refKf) * res.T_wc;
}

Tracker::Tracker(const RgbdCamera& camera, const TrackerOptions& options, std::uint64_t seed, const Eigen::Isometry3d& initialPose)
    : impl_(std::make_unique<Impl>(camera, options)) {
  impl_->seed = seed;
  impl_->initialTcw = initialPose.inverse();
  const FeatureGrid& g = impl_->extractor.emptyGrid();
  if (g.cols < 2 || g.rows < 2)
    throw Error("[vslam] cell_size: " + std::to_string(options.extractor.cell_size) + " px gives a " + std::to_string(g.cols) +
                "x" + std::to_string(g.rows) + " grid for a " + std::to_string(camera.width) + "x" +
                std::to_string(camera.height) + " image (expected at least 2x2 cells)");
}
Tracker::Tracker(const RgbdCamera& camera, const TrackerOptions& options, const Atlas& atlas, std::uint64_t seed)
    : Tracker(camera, options, seed) {
  const detail::AtlasData& d = detail::AtlasAccess::data(atlas);
  const RgbdCamera& a = d.camera;
  if (atlas.keyframeCount() == 0) throw Error("atlas: no keyframes to relocalise in");
  if (a.width != camera.width || a.height != camera.height || a.fx != camera.fx || a.fy != camera.fy || a.cx != camera.cx ||
      a.cy != camera.cy)
    throw Error("atlas: built with another camera (" + std::to_string(a.width) + "x" + std::to_string(a.height) + ", fx " +
                std::to_string(a.fx) + ") than the tracker's (" + std::to_string(camera.width) + "x" +
                std::to_string(camera.height) + ", fx " + std::to_string(camera.fx) + ")");
  if (d.levels != options.extractor.levels || d.scale != options.extractor.scale)
    throw Error("atlas: built with " + std::to_string(d.levels) + " pyramid levels of scale " + std::to_string(d.scale) +
                "; [vslam] levels and scale must match");
  Impl& m = *impl_;
  m.map = d.map;
  m.hasAtlas = true;
  m.relocalizing = true;
  m.initialized = true;
  m.stats.keyframes = m.map.keyframes.size();
  m.reloc = std::make_unique<detail::Relocalizer>(camera, options, m.invSigma2);
  if (d.reloc_index && d.reloc_index->vocabulary == options.reloc.vocabulary) {
    m.reloc->use(*d.reloc_index);
  } else {
    m.reloc->build(m.map);
    d.reloc_index = std::make_shared<const detail::RelocIndex>(m.reloc->index());
  }
}
Tracker::~Tracker() = default;
Tracker::Tracker(Tracker&&) noexcept = default;
Tracker& Tracker::operator=(Tracker&&) noexcept = default;

FrameResult Tracker::track(const RgbdInput& frame) {
  impl_->checkNotReleased();
  const auto t0 = Impl::Clock::now();
  return impl_->track(frame, impl_->extractor.extract(frame), t0);  // extract throws only for a size mismatch
}

FrameResult Tracker::track(const PreparedFrame& frame) {
  impl_->checkNotReleased();
  impl_->checkPrepared(frame);
  // The extraction ran elsewhere; its time counts as if it had run here, as in track(RgbdInput).
  const auto extraction = std::chrono::duration_cast<Impl::Clock::duration>(std::chrono::duration<double, std::milli>(frame.extract_ms));
  return impl_->track(frame.input, frame.features, Impl::Clock::now() - extraction);
}

void Tracker::Impl::checkNotReleased() const {
  if (released) throw Error("tracker: its map was handed over as an atlas (releaseAtlas); it tracks no more frames");
}

void Tracker::Impl::checkPrepared(const PreparedFrame& frame) const {
  if (frame.input.width != cam.width || frame.input.height != cam.height)
    throw Error("frame at t=" + std::to_string(frame.input.timestamp) + ": image is " + std::to_string(frame.input.width) + "x" +
                std::to_string(frame.input.height) + " (expected " + std::to_string(cam.width) + "x" + std::to_string(cam.height) +
                " as the camera '" + cam.name + "')");
  const FeatureGrid& a = frame.features.grid;
  const FeatureGrid& b = extractor.emptyGrid();
  if (a.cols != b.cols || a.rows != b.rows || a.cell_size != b.cell_size || a.min_x != b.min_x || a.min_y != b.min_y ||
      a.cells.size() != b.cells.size() || frame.features.grid_id.size() != frame.features.size() ||
      frame.features.descriptors.size() != frame.features.size())
    throw Error("frame at t=" + std::to_string(frame.input.timestamp) +
                ": prepared features are not on the tracker's grid (extract them with the tracker's camera and [vslam] options)");
}
TrackerStats Tracker::stats() const {
  TrackerStats s = impl_->stats;
  s.map_points = 0;
  for (const auto& p : impl_->map.points) s.map_points += !p.bad;
  return s;
}
const RgbdCamera& Tracker::camera() const { return impl_->cam; }
bool Tracker::relocalizing() const { return impl_->relocalizing; }
Eigen::Isometry3d Tracker::keyframePose(int id) const {
  const auto& kfs = impl_->map.keyframes;
  if (id < 0 || std::size_t(id) >= kfs.size())
    throw Error("tracker: no keyframe " + std::to_string(id) + " (the map has " + std::to_string(kfs.size()) + ")");
  return impl_->map.keyframePose(id).inverse();
}
Atlas Tracker::Impl::atlasOf(detail::Map compacted) const {
  detail::AtlasData d;
  d.camera = cam;
  d.levels = opt.extractor.levels;
  d.scale = opt.extractor.scale;
  d.map = std::move(compacted);
  return detail::AtlasAccess::make(std::move(d));
}
Atlas Tracker::atlas() const { return impl_->atlasOf(detail::compactMap(impl_->map)); }
Atlas Tracker::releaseAtlas() {
  Atlas a = impl_->atlasOf(detail::compactMap(std::move(impl_->map)));
  impl_->map = detail::Map();
  impl_->last = detail::Frame();
  impl_->reloc.reset();  // its keyframe database describes the map that is gone
  impl_->released = true;
  return a;
}
const TrackerOptions& Tracker::options() const { return impl_->opt; }

}  // namespace lightnav::vslam
