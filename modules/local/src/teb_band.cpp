#include "lightnav/local/teb_band.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lightnav::local {
namespace {

// `angle` plus the whole number of turns that brings it closest to `near`.
double unwrapNear(double angle, double near) { return near + wrapToPi(angle - near); }

// How many leading poses of a warm band pruning looks at for the car's new position.
constexpr std::size_t kPruneLookahead = 10;
// Fresh and resized bands space poses at most this share of max_pose_separation apart, so the
// optimiser has room before the separation constraint binds.
constexpr double kSpacingShare = 0.9;
// Pruning shortens the first interval with the first segment; below this share of it left, the
// first pose after the car is dropped too.
constexpr double kMergeShare = 0.5;

double segmentLength(const TebBand& b, std::size_t k) {
  return (b.poses[k + 1].position() - b.poses[k].position()).norm();
}

// Inserts the midpoint pose into interval k, halving its dt (and marks it new in `origin`).
void splitInterval(TebBand& band, std::size_t k, std::vector<int>& origin) {
  origin.insert(origin.begin() + long(k) + 1, -1);
  const Pose2& a = band.poses[k];
  const Pose2& b = band.poses[k + 1];
  const Pose2 mid{0.5 * (a.x + b.x), 0.5 * (a.y + b.y), 0.5 * (a.theta + b.theta)};
  band.poses.insert(band.poses.begin() + long(k) + 1, mid);
  band.dt[k] *= 0.5;
  band.dt.insert(band.dt.begin() + long(k) + 1, band.dt[k]);
}

}  // namespace

double TebBand::duration() const {
  double t = 0;
  for (double d : dt) t += d;
  return t;
}

PolylinePoint closestOnPolyline(const std::vector<Vec2>& polyline, const Vec2& p) {
  PolylinePoint best;
  if (polyline.empty()) return best;
  best.point = polyline.front();
  double bestDist = (p - polyline.front()).norm();
  for (std::size_t s = 0; s + 1 < polyline.size(); ++s) {
    const double len = (polyline[s + 1] - polyline[s]).norm();
    if (len > 0) {
      best.tangent = (polyline[s + 1] - polyline[s]) * (1.0 / len);
      break;
    }
  }
  double along = 0;
  for (std::size_t s = 0; s + 1 < polyline.size(); ++s) {
    const Vec2 a = polyline[s], d = polyline[s + 1] - a;
    const double len = d.norm();
    if (len <= 0) continue;
    const Vec2 u = d * (1.0 / len);
    const double t = std::clamp((p - a).dot(u), 0.0, len);
    const Vec2 q = a + u * t;
    const double dist = (p - q).norm();
    if (dist < bestDist) {
      bestDist = dist;
      best = {q, u, s, along + t};
    }
    along += len;
  }
  return best;
}

std::vector<Vec2> referenceWindow(const std::vector<Pose2>& reference, const Vec2& from, double length) {
  std::vector<Vec2> pts;
  pts.reserve(reference.size());
  for (const auto& r : reference) pts.push_back(r.position());
  const PolylinePoint c = closestOnPolyline(pts, from);
  std::vector<Vec2> window{c.point};
  double left = length;
  Vec2 at = c.point;
  for (std::size_t i = c.segment + 1; i < pts.size() && left > 0; ++i) {
    const double d = (pts[i] - at).norm();
    if (d <= 0) continue;
    if (d >= left) {
      window.push_back(at + (pts[i] - at) * (left / d));
      break;
    }
    window.push_back(pts[i]);
    left -= d;
    at = pts[i];
  }
  return window;
}

Vec2 pointAlong(const std::vector<Vec2>& polyline, double distance) {
  if (polyline.empty()) return {};
  double left = std::max(0.0, distance);
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Vec2 d = polyline[i + 1] - polyline[i];
    const double len = d.norm();
    if (len >= left && len > 0) return polyline[i] + d * (left / len);
    left -= len;
  }
  return polyline.back();
}

TebBand initialBand(const Pose2& start, const std::vector<Vec2>& path, double v_start, double v_max,
                    bool end_at_rest, const TebOptions& o, double pace) {
  std::vector<Vec2> route{start.position()};
  for (const auto& p : path)
    if ((p - route.back()).norm() > 1e-9) route.push_back(p);
  const double length = polylineLength(route);
  const double spacing = std::min(v_max * o.dt_ref, kSpacingShare * o.max_pose_separation);
  const int segments = std::clamp(int(std::ceil(length / spacing)), o.min_samples - 1, o.max_samples - 1);
  const double ds = length / segments;

  TebBand band;
  band.poses.push_back(start);
  for (int i = 1; i <= segments; ++i) {
    const double s = ds * i;
    const Vec2 p = pointAlong(route, s);
    // Heading along the route just before this point (the last pose: the route's final direction).
    const Vec2 behind = pointAlong(route, std::max(0.0, s - std::max(ds, 1e-3)));
    const Vec2 d = i == segments ? route.back() - route[route.size() >= 2 ? route.size() - 2 : 0] : p - behind;
    const double heading = d.norm() > 1e-9 ? std::atan2(d.y, d.x) : band.poses.back().theta;
    band.poses.push_back({p.x, p.y, unwrapNear(heading, band.poses.back().theta)});
  }
  for (int k = 0; k < segments; ++k) {
    const double mid = ds * (k + 0.5);
    double v = std::min(v_max, std::sqrt(v_start * v_start + 2 * o.acc_lim_x * mid));
    if (end_at_rest) v = std::min(v, std::sqrt(2 * o.acc_lim_x * std::max(0.0, length - mid)));
    v = std::max(v, 0.1 * v_max);
    band.dt.push_back(std::clamp(pace * ds / v, o.dt_min, o.dt_max));
  }
  return band;
}

int pruneBand(TebBand& band, const Pose2& start, double max_distance) {
  if (band.poses.size() < 2) return -1;
  // The segment the car is on: the nearest of the first few to it. (The nearest *pose* is not enough:
  // a car just short of it would start on the segment after it, and the first interval, kept at its
  // share, would then claim a speed the car does not have: measured, starting bands 5-10 m/s^2 off
  // the acceleration bound, and Ipopt spent its first iterations repairing that.)
  const std::size_t look = std::min(band.poses.size() - 1, kPruneLookahead);
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity(), along = 0;
  for (std::size_t k = 0; k < look; ++k) {
    const SegmentProjection pr = projectOntoSegment(start.position(), band.poses[k].position(), band.poses[k + 1].position());
    if (pr.distance < best) {
      best = pr.distance;
      nearest = k;
      along = pr.t;
    }
  }
  // Past the segment's end (outside a corner of the band): the car starts the next one.
  if (along >= 1.0) ++nearest;
  if (best > max_distance || band.poses.size() - nearest < 2) return -1;
  band.poses.erase(band.poses.begin(), band.poses.begin() + long(nearest));
  band.dt.erase(band.dt.begin(), band.dt.begin() + long(nearest));
  // Keep the headings continuous through the new start, then shift the band by whole turns so s_0's
  // heading is the car's own (bounded values over many cycles).
  const double startTheta = unwrapNear(start.theta, band.poses[0].theta);
  const double shift = start.theta - startTheta;
  // The car is part-way along the first segment: its interval shrinks with it (same speed).
  const double before = segmentLength(band, 0);
  band.poses[0] = {start.x, start.y, startTheta};
  const double share = before > 1e-9 ? std::min(1.0, segmentLength(band, 0) / before) : 1.0;
  if (share < kMergeShare && band.poses.size() > 2) {
    // Little of the first segment is left: a tiny first interval would turn small pose errors into
    // large accelerations. The car's segment absorbs the next one instead.
    band.dt[0] = share * band.dt[0] + band.dt[1];
    band.poses.erase(band.poses.begin() + 1);
    band.dt.erase(band.dt.begin() + 1);
    ++nearest;
  } else {
    band.dt[0] *= share;
  }
  for (auto& p : band.poses) p.theta += shift;
  return int(nearest);
}

bool resizeBand(TebBand& band, const TebOptions& o, std::vector<int>* originOut) {
  std::vector<int> origin(band.poses.size());
  for (std::size_t i = 0; i < origin.size(); ++i) origin[i] = int(i);
  const double hi = o.dt_ref + o.dt_hysteresis, lo = o.dt_ref - o.dt_hysteresis;
  // A few passes: merging two short intervals can make one long enough to split again.
  for (int pass = 0; pass < 3; ++pass) {
    bool changed = false;
    for (std::size_t k = 0; k < band.dt.size(); ++k) {
      const int n = int(band.poses.size());
      const double longest = kSpacingShare * o.max_pose_separation;
      // By length only past the hard bound itself (the end's segment after the end moved): a solved
      // band may use all of it.
      if ((band.dt[k] > hi || segmentLength(band, k) > o.max_pose_separation) && n < o.max_samples) {
        splitInterval(band, k, origin);
        changed = true;
      } else if (band.dt[k] < lo && n > o.min_samples && band.dt.size() >= 2) {
        // Remove the pose after the interval, or before it for the last one (the end stays).
        const std::size_t first = k + 1 < band.dt.size() ? k : k - 1;
        if ((band.poses[first + 2].position() - band.poses[first].position()).norm() > longest) continue;
        band.poses.erase(band.poses.begin() + long(first) + 1);
        origin.erase(origin.begin() + long(first) + 1);
        band.dt[first] += band.dt[first + 1];
        band.dt.erase(band.dt.begin() + long(first) + 1);
        changed = true;
      }
    }
    if (!changed) break;
  }
  // A pruned band can be left with fewer than min_samples poses: split its longest intervals.
  while (int(band.poses.size()) < o.min_samples && !band.dt.empty()) {
    splitInterval(band, std::size_t(std::max_element(band.dt.begin(), band.dt.end()) - band.dt.begin()), origin);
  }
  bool changed = false;
  for (std::size_t i = 0; i < origin.size(); ++i) changed = changed || origin[i] != int(i);
  if (originOut) *originOut = std::move(origin);
  return changed;
}

}  // namespace lightnav::local
