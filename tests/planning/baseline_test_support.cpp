#include "baseline_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lightnav/common/error.h"

namespace lightnav::testutil {

using planning::PlanningProblem;
using planning::PlanResult;

PlanningProblem emptyRoom() {
  PlanningProblem p;
  p.start = {-3, -2, 0};
  p.goal = {3, 2};
  return p;
}

double centreClearance(const PlanningProblem& p, const Vec2& q) {
  double c = std::min({q.x - p.room.min_x, p.room.max_x - q.x, q.y - p.room.min_y, p.room.max_y - q.y});
  for (const auto& o : p.obstacles)
    c = std::min(c, o.round ? std::max(0.0, (q - o.rect.center).norm() - o.rect.length / 2) : pointRectDistance(q, o.rect));
  return c;
}

double minCentreClearance(const PlanningProblem& p, const PlanResult& r) {
  double c = INFINITY;
  for (const auto& s : r.trajectory) c = std::min(c, centreClearance(p, s.pose.position()));
  return c;
}

void expectWithinLimits(const PlanningProblem& p, const PlanResult& r) {
  for (const auto& s : r.trajectory) {
    ASSERT_TRUE(std::isfinite(s.v) && std::isfinite(s.omega));
    EXPECT_GE(s.v, 0.0);
    EXPECT_LE(s.v, p.vehicle.v_max + 1e-12);
    EXPECT_LE(std::abs(s.omega), p.vehicle.omega_max + 1e-12);
  }
}

void expectUnknownKeyRejected(const std::function<void()>& load, const std::string& typo, const std::string& meant) {
  try {
    load();
    ADD_FAILURE() << "the unknown key '" << typo << "' was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(typo), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(meant), std::string::npos) << e.what();
  }
}

}  // namespace lightnav::testutil
