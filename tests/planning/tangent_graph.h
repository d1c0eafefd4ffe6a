#pragma once
// Test oracle: the exact shortest path from a to b around disjoint circular obstacles, on the
// tangent visibility graph (tangent segments between start, goal and circles, plus arcs along the
// circles), by Dijkstra. Independent of the planners under test.
#include <vector>

#include "lightnav/common/geometry.h"

namespace lightnav::testutil {

double shortestPathAroundCircles(const Vec2& a, const Vec2& b, const std::vector<Circle>& circles);

}  // namespace lightnav::testutil
