#include "lightnav/vslam/matching.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lightnav::vslam {
namespace {

struct Best {
  int index = -1, dist = std::numeric_limits<int>::max(), second = std::numeric_limits<int>::max();
  void offer(int i, int d) {
    if (d < dist || (d == dist && i < index)) {
      second = dist;
      dist = d, index = i;
    } else if (d < second) {
      second = d;
    }
  }
};

bool levelsCompatible(int a, int b, int window) { return a < 0 || b < 0 || std::abs(a - b) <= window; }

}  // namespace

std::vector<Match> matchByProjection(const std::vector<MatchSource>& sources, const FeatureSet& cur,
                                     const MatchOptions& o, const std::vector<char>* taken, MatchStats* stats) {
  MatchStats st;
  st.sources = int(sources.size());
  std::vector<Match> out;
  const FeatureGrid& g = cur.grid;
  if (cur.keypoints.empty() || sources.empty() || g.cols == 0) {
    if (stats) *stats = st;
    return out;
  }
  // The search radius per pyramid level, squared; computed once here, not per candidate.
  std::array<double, 16> radiusSq{};
  for (std::size_t l = 0; l < radiusSq.size(); ++l) {
    const double r = o.radius * std::pow(o.radius_scale, int(l));
    radiusSq[l] = r * r;
  }
  const auto near = [&](const Eigen::Vector2d& a, double x, double y, int level) {
    if (o.radius <= 0) return true;
    const std::size_t l = std::size_t(std::clamp(level, 0, int(radiusSq.size()) - 1));
    return (a.x() - x) * (a.x() - x) + (a.y() - y) * (a.y() - y) <= radiusSq[l];
  };

  // Forward: every source's best feature.
  std::vector<int> proposal(sources.size(), -1), proposalDist(sources.size(), 0);
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const MatchSource& src = sources[s];
    if (!std::isfinite(src.predicted.x()) || !std::isfinite(src.predicted.y())) {
      ++st.no_candidate;
      continue;
    }
    int c0, r0;
    g.cellCoords(src.predicted.x(), src.predicted.y(), c0, r0);
    Best best;
    for (int r = std::max(0, r0 - o.ring); r <= std::min(g.rows - 1, r0 + o.ring); ++r)
      for (int c = std::max(0, c0 - o.ring); c <= std::min(g.cols - 1, c0 + o.ring); ++c)
        for (int f : g.cells[std::size_t(r) * g.cols + c]) {
          if (taken && (*taken)[std::size_t(f)]) continue;
          const Keypoint& k = cur.keypoints[std::size_t(f)];
          if (!levelsCompatible(src.level, k.level, o.level_window)) continue;
          if (!near(src.predicted, k.ux, k.uy, src.level >= 0 ? src.level : k.level)) continue;
          best.offer(f, hammingDistance(src.descriptor, cur.descriptors[std::size_t(f)]));
        }
    if (best.index < 0) {
      ++st.no_candidate;
      continue;
    }
    if (best.dist > o.max_distance) {
      ++st.rejected_distance;
      continue;
    }
    if (o.ratio < 1 && best.second != std::numeric_limits<int>::max() && double(best.dist) >= o.ratio * best.second) {
      ++st.rejected_ratio;
      continue;
    }
    proposal[s] = best.index;
    proposalDist[s] = best.dist;
  }

  // Backward: each proposed feature's best source among the sources predicted near it.
  std::vector<std::vector<int>> srcCells;
  if (o.mutual) {
    srcCells.assign(g.cells.size(), {});
    for (std::size_t s = 0; s < sources.size(); ++s) {
      if (!std::isfinite(sources[s].predicted.x()) || !std::isfinite(sources[s].predicted.y())) continue;
      int c, r;
      g.cellCoords(sources[s].predicted.x(), sources[s].predicted.y(), c, r);
      srcCells[std::size_t(r) * g.cols + c].push_back(int(s));
    }
  }
  std::vector<int> owner(cur.keypoints.size(), -1);  // without the mutual check: best distance wins
  for (std::size_t s = 0; s < sources.size(); ++s) {
    const int f = proposal[s];
    if (f < 0) continue;
    const Keypoint& k = cur.keypoints[std::size_t(f)];
    if (o.mutual) {
      int c0, r0;
      g.cellCoords(k.ux, k.uy, c0, r0);
      Best best;
      for (int r = std::max(0, r0 - o.ring); r <= std::min(g.rows - 1, r0 + o.ring); ++r)
        for (int c = std::max(0, c0 - o.ring); c <= std::min(g.cols - 1, c0 + o.ring); ++c)
          for (int t : srcCells[std::size_t(r) * g.cols + c]) {
            const MatchSource& other = sources[std::size_t(t)];
            if (!levelsCompatible(other.level, k.level, o.level_window)) continue;
            if (!near(other.predicted, k.ux, k.uy, other.level >= 0 ? other.level : k.level)) continue;
            best.offer(t, hammingDistance(other.descriptor, cur.descriptors[std::size_t(f)]));
          }
      if (best.index != int(s)) {
        ++st.rejected_mutual;
        proposal[s] = -1;
        continue;
      }
    }
    if (o.direction_check && sources[s].has_previous) {
      const Eigen::Vector2d a = sources[s].predicted - sources[s].previous;
      const Eigen::Vector2d b = Eigen::Vector2d(k.ux, k.uy) - sources[s].previous;
      if (a.norm() >= o.min_flow_px && b.norm() >= o.min_flow_px) {
        const double cosine = a.dot(b) / (a.norm() * b.norm());
        if (cosine < std::cos(o.max_direction_angle_deg * 3.14159265358979323846 / 180.0)) {
          ++st.rejected_direction;
          proposal[s] = -1;
          continue;
        }
      }
    }
    const int prev = owner[std::size_t(f)];
    if (prev >= 0) {  // only without the mutual check: keep the better source
      if (proposalDist[s] < proposalDist[std::size_t(prev)]) {
        proposal[std::size_t(prev)] = -1;
        owner[std::size_t(f)] = int(s);
      } else {
        proposal[s] = -1;
      }
      ++st.rejected_mutual;
      continue;
    }
    owner[std::size_t(f)] = int(s);
  }
  for (std::size_t s = 0; s < sources.size(); ++s)
    if (proposal[s] >= 0) out.push_back({int(s), proposal[s], proposalDist[s]});
  st.matched = int(out.size());
  if (stats) *stats = st;
  return out;
}

}  // namespace lightnav::vslam
