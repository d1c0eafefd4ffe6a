// SRP: enclosing circles and safety radii (the paper's eq. for r_i), and the circle index.
#include <gtest/gtest.h>

#include <algorithm>

#include "lightnav/common/random.h"
#include "lightnav/planning/srp.h"

using namespace lightnav;
using namespace lightnav::planning;

TEST(Srp, RadiusIsHalfDiagonalPlusSafeRadius) {
  const std::vector<MapObstacle> obs = {{{{0, 0}, 1.0, 1.0, 0.3}, false}, {{{2, 1}, 3.0, 0.4, 0}, false}, {{{-2, 0}, 0.6, 0.6, 0}, true}};
  const auto c = srpCircles(obs, 0.25);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_NEAR(c[0].radius, std::sqrt(0.5) + 0.25, 1e-12);
  EXPECT_NEAR(c[1].radius, std::sqrt(1.5 * 1.5 + 0.2 * 0.2) + 0.25, 1e-12);
  EXPECT_NEAR(c[2].radius, 0.3 + 0.25, 1e-12);  // a disc encloses itself
  // The enclosing circle contains every corner of the rectangle.
  for (const auto& corner : obs[1].rect.corners()) EXPECT_LE((corner - c[1].center).norm(), c[1].radius - 0.25 + 1e-12);
  EXPECT_NEAR(srpBarrier(c[0], {2, 0}), 4 - c[0].radius * c[0].radius, 1e-12);
}

TEST(Srp, CircleIndexFindsExactlyTheNearCircles) {
  Random rng(3);
  std::vector<Circle> circles;
  for (int i = 0; i < 400; ++i) circles.push_back({{rng.uniform(-20, 20), rng.uniform(-20, 20)}, rng.uniform(0.2, 1.5)});
  const CircleIndex index(circles, 2.0);
  std::vector<int> got;
  for (int q = 0; q < 200; ++q) {
    const Vec2 p{rng.uniform(-22, 22), rng.uniform(-22, 22)};
    const double range = rng.uniform(0.5, 3);
    index.near(p, range, got);
    std::vector<int> want;
    for (int i = 0; i < int(circles.size()); ++i)
      if ((p - circles[i].center).norm() - circles[i].radius <= range) want.push_back(i);
    EXPECT_EQ(got, want);
  }
}
