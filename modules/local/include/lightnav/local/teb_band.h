#pragma once
// The timed elastic band as plain values, and the geometric steps around its optimisation: the
// reference window it follows, a fresh band along that window, pruning a warm band to the car's new
// pose, and teb's resizing so every time interval stays near dt_ref.
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/local/teb_options.h"

namespace lightnav::local {

// Poses s_0..s_{n-1} and the time intervals between them (dt[k] from s_k to s_{k+1}, s).
// Headings are continuous along the band (not wrapped), so differences are turn angles.
struct TebBand {
  std::vector<Pose2> poses;
  std::vector<double> dt;  // size poses - 1
  double duration() const;
  bool empty() const { return poses.empty(); }
};

// The closest point of a polyline to a point, with the polyline's unit tangent there.
struct PolylinePoint {
  Vec2 point;
  Vec2 tangent{1, 0};
  std::size_t segment = 0;  // index of the segment it lies on
  double along = 0;         // arc length from the polyline's first point (m)
};
PolylinePoint closestOnPolyline(const std::vector<Vec2>& polyline, const Vec2& p);

// The reference from its point closest to `from` on, `length` of arc long at most (shorter when the
// reference ends first). The first point is that closest point. At least one point.
std::vector<Vec2> referenceWindow(const std::vector<Pose2>& reference, const Vec2& from, double length);

// The point `distance` of arc along a polyline (clamped to its ends).
Vec2 pointAlong(const std::vector<Vec2>& polyline, double distance);

// A fresh band from `start` along `path` (path's last point is the band's end): poses equally spaced
// in arc length, about one per v_max * dt_ref, headings along the path (the start's own heading
// first), time intervals from a speed profile that accelerates from v_start at acc_lim_x (and
// brakes to rest at the end when `end_at_rest`). `pace` > 1 stretches every interval by that factor
// (a later arrival everywhere: a starting point that lets crossing obstacles pass first).
TebBand initialBand(const Pose2& start, const std::vector<Vec2>& path, double v_start, double v_max,
                    bool end_at_rest, const TebOptions& options, double pace = 1.0);

// Drops the poses of a warm band behind the car (teb's updateAndPruneTEB): the first pose of the
// segment the car is on (the nearest to `start` among the first few) becomes s_0 and is replaced by
// `start` (its heading shifted by whole turns to stay continuous with the band); the first interval
// shrinks with what is left of the segment, so the band's first speed is the one it had there.
// Returns how many poses were dropped, or -1, leaving the band alone, when the car is farther than
// `max_distance` from every segment considered or too little band is left.
int pruneBand(TebBand& band, const Pose2& start, double max_distance);

// teb's autoResize: splits intervals above dt_ref + dt_hysteresis (inserting the midpoint pose) and
// merges those below dt_ref - dt_hysteresis (removing a pose, never s_0 or the end), within
// [min_samples, max_samples] poses (a band below min_samples gets its longest intervals split).
// Returns true if it inserted or removed a pose. `origin` (optional) receives, per pose of the
// resized band, its index in the band before (-1 for an inserted pose).
bool resizeBand(TebBand& band, const TebOptions& options, std::vector<int>* origin = nullptr);

}  // namespace lightnav::local
