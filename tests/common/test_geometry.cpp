// Exact distances between rectangles, discs and points against dense sampling.
#include <gtest/gtest.h>

#include <limits>

#include "lightnav/common/geometry.h"
#include "lightnav/common/random.h"

using namespace lightnav;

namespace {
// Distance between two rectangles by sampling both boundaries densely (an upper bound, close).
double sampledDistance(const OrientedRect& a, const OrientedRect& b) {
  auto boundary = [](const OrientedRect& r) {
    std::vector<Vec2> pts;
    const auto c = r.corners();
    for (int i = 0; i < 4; ++i)
      for (int k = 0; k < 400; ++k) pts.push_back(c[i] + (c[(i + 1) % 4] - c[i]) * (k / 400.0));
    return pts;
  };
  double d = std::numeric_limits<double>::infinity();
  for (const auto& p : boundary(a)) d = std::min(d, pointRectDistance(p, b));
  return d;
}
}  // namespace

TEST(Geometry, WrapToPi) {
  EXPECT_NEAR(wrapToPi(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrapToPi(-0.5), -0.5, 1e-15);
  EXPECT_NEAR(wrapToPi(2 * kPi + 0.25), 0.25, 1e-12);
}

TEST(Geometry, RectRectDistanceMatchesSampling) {
  Random rng(11);
  int apart = 0;
  for (int i = 0; i < 300; ++i) {
    const OrientedRect a{{rng.uniform(-2, 2), rng.uniform(-2, 2)}, rng.uniform(0.1, 1.5), rng.uniform(0.1, 1.5), rng.uniform(-3, 3)};
    const OrientedRect b{{rng.uniform(-2, 2), rng.uniform(-2, 2)}, rng.uniform(0.1, 1.5), rng.uniform(0.1, 1.5), rng.uniform(-3, 3)};
    const double exact = rectRectDistance(a, b);
    const double sampled = std::min(sampledDistance(a, b), sampledDistance(b, a));
    if (exact > 0) ++apart;
    EXPECT_NEAR(exact, sampled, 5e-3) << "case " << i;
    EXPECT_LE(exact, sampled + 1e-12);
  }
  EXPECT_GT(apart, 50);  // the sample covers both separated and overlapping pairs
}

TEST(Geometry, PointRectAndCircle) {
  const OrientedRect r{{0, 0}, 2, 1, kPi / 2};  // rotated: 1 wide in x, 2 long in y
  EXPECT_NEAR(pointRectDistance({1.5, 0}, r), 1.0, 1e-12);
  EXPECT_NEAR(pointRectDistance({0, 2}, r), 1.0, 1e-12);
  EXPECT_EQ(pointRectDistance({0.1, 0.5}, r), 0.0);
  EXPECT_NEAR(rectCircleDistance(r, {{3, 0}, 0.5}), 2.0, 1e-12);
}

// The projection's point is the segment's nearest: no sample of the segment is nearer to p, and
// t is clamped to the ends (a degenerate segment projects onto its one point, t = 0).
TEST(Geometry, ProjectionOntoASegmentIsItsNearestPoint) {
  Random rng(12);
  for (int i = 0; i < 200; ++i) {
    const Vec2 a{rng.uniform(-2, 2), rng.uniform(-2, 2)}, b{rng.uniform(-2, 2), rng.uniform(-2, 2)};
    const Vec2 p{rng.uniform(-3, 3), rng.uniform(-3, 3)};
    const SegmentProjection pr = projectOntoSegment(p, a, b);
    ASSERT_GE(pr.t, 0.0);
    ASSERT_LE(pr.t, 1.0);
    EXPECT_NEAR((a + (b - a) * pr.t - p).norm(), pr.distance, 1e-12);
    double sampled = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 1000; ++k) sampled = std::min(sampled, (a + (b - a) * (k / 1000.0) - p).norm());
    EXPECT_LE(pr.distance, sampled + 1e-12) << "case " << i;
    EXPECT_NEAR(pr.distance, sampled, 5e-3) << "case " << i;
  }
  EXPECT_EQ(projectOntoSegment({3, 1}, {0, 0}, {2, 0}).t, 1.0);
  EXPECT_EQ(projectOntoSegment({-1, 1}, {0, 0}, {2, 0}).t, 0.0);
  const SegmentProjection point = projectOntoSegment({3, 4}, {0, 0}, {0, 0});
  EXPECT_EQ(point.t, 0.0);
  EXPECT_DOUBLE_EQ(point.distance, 5.0);
}
