#include "lightnav/vslam/atlas.h"

#include <chrono>
#include <cmath>
#include <sys/stat.h>

#include "atlas_data.h"
#include "atlas_file.h"
#include "full_ba.h"
#include "lightnav/vslam/tracker_options.h"
#include "loop_closing.h"
#include "relocalizer.h"
#include "lightnav/common/atomic_file.h"
#include "lightnav/common/error.h"
#include "lightnav/common/stopwatch.h"

namespace lightnav::vslam {

struct Atlas::Impl {
  detail::AtlasData data;
};

namespace detail {

namespace {

// Keeps the good points of `m` (its keyframes and points already copied or moved in), renumbered,
// with the tracker's per-frame scratch cleared.
void dropBadPoints(Map& m) {
  m.dropBadPoints();
  for (MapPoint& mp : m.points) mp.matched_in_frame = -1, mp.local_map_frame = -1;
}

}  // namespace

Map compactMap(const Map& in) {
  Map m;
  m.keyframes = in.keyframes;
  m.points.reserve(in.points.size());
  for (const MapPoint& p : in.points) {
    if (p.bad) {
      m.points.emplace_back().bad = true;  // an empty placeholder, dropped below: bad points are not copied
      continue;
    }
    m.points.push_back(p);
  }
  dropBadPoints(m);
  return m;
}

Map compactMap(Map&& in) {
  Map m;
  m.keyframes = std::move(in.keyframes);
  m.points = std::move(in.points);
  dropBadPoints(m);
  return m;
}

const AtlasData& AtlasAccess::data(const Atlas& a) { return a.impl_->data; }
AtlasData& AtlasAccess::data(Atlas& a) { return a.impl_->data; }
Atlas AtlasAccess::make(AtlasData d) {
  Atlas a;
  a.impl_->data = std::move(d);
  return a;
}

}  // namespace detail

namespace {

std::vector<double> invSigma2Of(const detail::AtlasData& d) {
  std::vector<double> v;
  for (int l = 0; l < d.levels; ++l) v.push_back(1.0 / std::pow(d.scale, 2.0 * l));
  return v;
}

detail::LocalBaOptions baOptions(const GlobalBaOptions& o) {
  detail::LocalBaOptions lo;
  lo.iterations = o.iterations;
  lo.chi2_mono = o.chi2_mono;
  lo.chi2_stereo = o.chi2_stereo;
  return lo;
}

}  // namespace

Atlas::Atlas() : impl_(std::make_unique<Impl>()) {}
Atlas::~Atlas() = default;
Atlas::Atlas(const Atlas& o) : impl_(std::make_unique<Impl>(*o.impl_)) {}
Atlas& Atlas::operator=(const Atlas& o) {
  if (this != &o) *impl_ = *o.impl_;
  return *this;
}
Atlas::Atlas(Atlas&&) noexcept = default;
Atlas& Atlas::operator=(Atlas&&) noexcept = default;

std::size_t Atlas::keyframeCount() const {
  std::size_t n = 0;
  for (const auto& k : impl_->data.map.keyframes) n += !k.bad;
  return n;
}
std::size_t Atlas::pointCount() const { return impl_->data.map.points.size(); }

std::vector<StampedPose> Atlas::keyframePoses() const {
  std::vector<StampedPose> v;
  const detail::Map& m = impl_->data.map;
  for (const auto& k : m.keyframes) v.push_back({k.timestamp, m.keyframePose(k.id).inverse()});
  return v;
}
std::vector<Eigen::Vector3d> Atlas::pointPositions() const {
  std::vector<Eigen::Vector3d> v;
  for (const auto& p : impl_->data.map.points) v.push_back(p.X);
  return v;
}
std::vector<Descriptor> Atlas::pointDescriptors() const {
  std::vector<Descriptor> v;
  for (const auto& p : impl_->data.map.points) v.push_back(p.descriptor);
  return v;
}
const RgbdCamera& Atlas::camera() const { return impl_->data.camera; }
int Atlas::pyramidLevels() const { return impl_->data.levels; }
double Atlas::pyramidScale() const { return impl_->data.scale; }

double Atlas::reprojectionCost(const GlobalBaOptions& o) const {
  return detail::reprojectionCost(impl_->data.map, impl_->data.camera, invSigma2Of(impl_->data), baOptions(o));
}

RevisitReport Atlas::closeRevisits(const TrackerOptions& options, std::uint64_t seed) {
  const auto t0 = std::chrono::steady_clock::now();
  detail::AtlasData& d = impl_->data;
  TrackerOptions o = options;
  o.extractor.levels = d.levels;  // the atlas's pyramid, not the caller's
  o.extractor.scale = d.scale;
  const std::vector<double> invSigma2 = invSigma2Of(d);
  // The pass picks its candidates by geometry: the relocaliser's check is used, not its vocabulary.
  const detail::Relocalizer check(d.camera, o, invSigma2);
  RevisitReport rep = detail::LoopCloser(d.camera, o, invSigma2).closeRevisits(d.map, check, seed);
  d.map = detail::compactMap(d.map);
  d.reloc_index.reset();
  rep.ms = msSince(t0);
  return rep;
}

GlobalBaReport Atlas::globalBundleAdjustment(const GlobalBaOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  detail::AtlasData& d = impl_->data;
  int origin = -1;
  const detail::LocalBaReport r = detail::fullBundleAdjustment(d.map, d.camera, invSigma2Of(d), d.scale, d.levels, baOptions(o), &origin);
  // Observations erased as outliers may leave points without any: drop them from the atlas.
  d.map = detail::compactMap(d.map);
  d.reloc_index.reset();
  GlobalBaReport rep;
  rep.keyframes = r.keyframes;
  rep.fixed_keyframes = r.fixed_keyframes;
  rep.origin_keyframe = origin;
  rep.points = r.points;
  rep.observations = r.observations;
  rep.moved_with_reference = r.moved_with_reference;
  rep.outliers_removed = r.outliers_removed;
  rep.cost_before = r.chi2_before;
  rep.cost_first_pass = r.chi2_first_pass;
  rep.cost_after = r.chi2_after;
  rep.ms = msSince(t0);
  return rep;
}

void Atlas::save(const std::string& dir) const {
  makeDirectories(dir);
  writeFileAtomically(joinPath(dir, kFileName), detail::encodeAtlas(impl_->data));
}

Atlas Atlas::load(const std::string& dir) {
  const std::string path = joinPath(dir, kFileName);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw Error(path + ": no such file (expected an atlas saved by lightnav map)");
  if (!S_ISREG(st.st_mode)) throw Error(path + ": not a regular file");
  return detail::AtlasAccess::make(detail::decodeAtlas(readWholeFile(path), path));
}

}  // namespace lightnav::vslam
