#pragma once
// Circles that cover an oriented rectangle, for the SRP planners (the paper's III.D). The paper uses
// one circle: the rectangle's circumscribed circle. A long rectangle is covered less conservatively
// by n circles: the rectangle cut into n equal pieces across its long axis, each piece's
// circumscribed circle. The total area n*pi*((L/2n)^2 + (W/2)^2) is smallest at n = L / W, so
// coverCircles takes n = round(L / W) clamped to [1, max_circles].
#include <string>
#include <vector>

#include "lightnav/common/config.h"
#include "lightnav/common/geometry.h"

namespace lightnav::mapping {

enum class CircleCover { Single, Multiple };

struct CircleCoverOptions {
  CircleCover cover = CircleCover::Single;  // the paper's single enclosing circle by default
  int max_circles = 8;                      // Multiple: at most this many circles per rectangle

  static CircleCoverOptions readFrom(ConfigSection& section);
};

// The paper's circle: centre of the rectangle, radius sqrt((L/2)^2 + (W/2)^2).
Circle enclosingCircle(const OrientedRect& rect);
// n circumscribed circles of n equal pieces along the long axis (n = 1: enclosingCircle).
std::vector<Circle> coverWithCircles(const OrientedRect& rect, int n);
// By the options: Single gives enclosingCircle, Multiple the n above.
std::vector<Circle> coverCircles(const OrientedRect& rect, const CircleCoverOptions& options);

}  // namespace lightnav::mapping
