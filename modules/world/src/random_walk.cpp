#include "random_walk.h"

#include <algorithm>
#include <cmath>

#include "lightnav/common/text.h"

namespace lightnav::world {
namespace {

constexpr int kTriesPerLeg = 200;      // rejection sampling of one leg's end point
constexpr std::size_t kMaxLegs = 20000;  // a walk longer than this shuttles back along itself

// Whether the walker's footprint, swept along [a, b], stays clear of every static obstacle: checked
// every 5 cm with the footprint's enclosing circle.
bool legIsClear(const Obstacle& walker, const std::vector<Obstacle>& others, const Vec2& a, const Vec2& b) {
  const double reach = halfDiagonal(walker.length, walker.width);
  const double len = (b - a).norm();
  const int steps = std::max(1, int(std::ceil(len / 0.05)));
  for (int i = 0; i <= steps; ++i) {
    const Vec2 p = a + (b - a) * (double(i) / steps);
    for (const Obstacle& o : others)
      if (&o != &walker && !o.isMoving() && o.walk_radius <= 0 && o.distanceAt(p, 0) < reach) return false;
  }
  return true;
}

}  // namespace

std::vector<Vec2> randomWalkPath(const Obstacle& walker, const std::vector<Obstacle>& others, double duration,
                                 Random rng, const Config& config, const std::string& section) {
  const double R = walker.walk_radius;
  std::vector<Vec2> path{walker.center};
  double length = 0;
  const double wanted = walker.speed * duration + kMinWalkLeg;
  while (length < wanted && path.size() < kMaxLegs) {
    const Vec2 from = path.back();
    bool found = false;
    for (int t = 0; t < kTriesPerLeg && !found; ++t) {
      // Uniform over the disc: radius by the square root of a uniform draw.
      const double r = R * std::sqrt(rng.uniform()), a = rng.uniform(-M_PI, M_PI);
      const Vec2 to = walker.center + Vec2{r * std::cos(a), r * std::sin(a)};
      if ((to - from).norm() < kMinWalkLeg || !legIsClear(walker, others, from, to)) continue;
      length += (to - from).norm();
      path.push_back(to);
      found = true;
    }
    if (!found)
      config.fail(section, "walk", "no leg of at least " + formatNumber(kMinWalkLeg) + " m from (" + formatNumber(from.x) +
                  ", " + formatNumber(from.y) + ") stays clear of the static obstacles within " + formatNumber(R) +
                  " m of the centre (expected room to walk: move the centre or change walk)");
  }
  return path;
}

}  // namespace lightnav::world
