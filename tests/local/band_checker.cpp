#include "band_checker.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lightnav::local::test {
namespace {

double distanceToPolyline(const std::vector<Pose2>& ref, const Vec2& p) {
  double best = (ref.front().position() - p).norm();
  for (std::size_t i = 0; i + 1 < ref.size(); ++i)
    best = std::min(best, pointSegmentDistance(p, ref[i].position(), ref[i + 1].position()));
  return best;
}

std::string at(const char* what, std::size_t k, double value, double limit) {
  std::ostringstream s;
  s << what << " at " << k << ": " << value << " (limit " << limit << ")";
  return s.str();
}

}  // namespace

std::vector<std::string> checkPlan(const LocalProblem& pr, const LocalPlan& plan, const TebOptions& o,
                                   const CheckTolerances& tol) {
  std::vector<std::string> bad;
  const auto& P = plan.poses;
  if (P.size() < 2 || plan.dt.size() + 1 != P.size()) {
    bad.push_back("band has " + std::to_string(P.size()) + " poses and " + std::to_string(plan.dt.size()) + " dts");
    return bad;
  }
  if ((P[0].position() - pr.start.position()).norm() > tol.position ||
      std::abs(std::remainder(P[0].theta - pr.start.theta, 2 * kPi)) > tol.position)
    bad.push_back("band does not start at the car");
  if (distanceToPolyline(pr.reference, P.back().position()) > tol.position) bad.push_back("band end is off the reference");

  const double vmax = pr.vehicle.v_max, wmax = pr.vehicle.omega_max;
  std::vector<double> v, w, t{0.0};
  for (std::size_t k = 0; k + 1 < P.size(); ++k) {
    const double dt = plan.dt[k];
    if (dt < o.dt_min - tol.time || dt > o.dt_max + tol.time) bad.push_back(at("dt out of bounds", k, dt, o.dt_min));
    const double dx = P[k + 1].x - P[k].x, dy = P[k + 1].y - P[k].y;
    const double mean = 0.5 * (P[k].theta + P[k + 1].theta);
    const double slip = -std::sin(mean) * dx + std::cos(mean) * dy;
    if (std::abs(slip) > tol.lateral) bad.push_back(at("sideways slip", k, slip, tol.lateral));
    const double ahead = std::cos(P[k].theta) * dx + std::sin(P[k].theta) * dy;
    if (ahead < -tol.distance) bad.push_back(at("driving backwards", k, ahead, 0));
    v.push_back(std::hypot(dx, dy) / dt);
    w.push_back((P[k + 1].theta - P[k].theta) / dt);
    if (v.back() > vmax + tol.speed) bad.push_back(at("speed", k, v.back(), vmax));
    if (std::abs(w.back()) > wmax + tol.speed) bad.push_back(at("turn rate", k, w.back(), wmax));
    t.push_back(t.back() + dt);
  }
  const double v0 = std::clamp(pr.v, 0.0, vmax), w0 = std::clamp(pr.omega, -wmax, wmax);
  auto accel = [&](const std::vector<double>& rate, double start, double lim, const char* what) {
    const double a0 = (rate[0] - start) / plan.dt[0];
    if (std::abs(a0) > lim + tol.acceleration) bad.push_back(at(what, 0, a0, lim));
    for (std::size_t k = 0; k + 1 < rate.size(); ++k) {
      const double a = 2 * (rate[k + 1] - rate[k]) / (plan.dt[k] + plan.dt[k + 1]);
      if (std::abs(a) > lim + tol.acceleration) bad.push_back(at(what, k + 1, a, lim));
    }
  };
  accel(v, v0, o.acc_lim_x, "acceleration");
  accel(w, w0, o.acc_lim_theta, "angular acceleration");
  // A band that ends at the goal comes to rest there within the limits.
  if (pr.reference_ends_at_goal && (P.back().position() - pr.reference.back().position()).norm() <= tol.position) {
    const double stop = v.back() / plan.dt.back(), turnStop = std::abs(w.back()) / plan.dt.back();
    if (stop > o.acc_lim_x + tol.acceleration) bad.push_back(at("braking to rest", v.size() - 1, stop, o.acc_lim_x));
    if (turnStop > o.acc_lim_theta + tol.acceleration)
      bad.push_back(at("turning to rest", w.size() - 1, turnStop, o.acc_lim_theta));
  }

  for (std::size_t i = 1; i < P.size(); ++i)
    for (std::size_t j = 0; j < pr.obstacles.size(); ++j) {
      const auto& ob = pr.obstacles[j];
      const double gap = (P[i].position() - ob.centerAt(t[i])).norm() - ob.radiusAt(t[i]) - pr.clearance;
      if (gap < -tol.distance) bad.push_back(at("obstacle clearance (pose)", i, gap, 0));
    }
  for (std::size_t i = 1; i < P.size(); ++i)
    for (const LocalWall& wall : pr.walls) {
      const double gap = wall.normal.dot(P[i].position()) - wall.offset - pr.clearance;
      if (gap < -tol.distance) bad.push_back(at("wall clearance (pose)", i, gap, 0));
    }
  if (plan.v < 0 || plan.v > vmax || std::abs(plan.omega) > wmax) bad.push_back("command outside the limits");
  return bad;
}

}  // namespace lightnav::local::test
