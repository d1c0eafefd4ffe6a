#include "lightnav/nav/depth_stop_check.h"

#include <cmath>
#include <limits>

#include "lightnav/render/camera_model.h"

namespace lightnav::nav {
namespace {

constexpr double kStraight = 1e-6;  // |curvature| below this (1/m): a straight path

// The speed from which braking at `a` after `latency` stops within `distance`:
// v latency + v^2 / (2 a) = distance.
double stoppingSpeed(double distance, double a, double latency) {
  if (!(distance > 0)) return 0;
  return a * (-latency + std::sqrt(latency * latency + 2 * distance / a));
}

// Where, in the car's frame, a frame sees the whole height band [z_min, z_max]: ahead of the camera
// by at least `near` (its minimum range, and the distance from which its vertical view spans the
// band) and within its horizontal view.
struct ViewRegion {
  Vec2 camera;                  // the camera's position on the car (m)
  double yaw = 0;               // its heading on the car (rad)
  double near = 0;              // (m)
  double tan_half_width = 0;    // tan of the horizontal half field of view
  bool contains(const Vec2& p) const {
    const Vec2 d = p - camera;
    const double f = std::cos(yaw) * d.x + std::sin(yaw) * d.y, l = -std::sin(yaw) * d.x + std::cos(yaw) * d.y;
    return f >= near && std::abs(l) <= f * tan_half_width;
  }
};

ViewRegion viewRegion(const render::RgbdFrame& frame, const DepthStopOptions& o) {
  const render::PinholeIntrinsics& k = frame.intrinsics;
  const render::Pose3& m = frame.sensor_on_car;
  ViewRegion v;
  v.camera = {m.x, m.y};
  v.yaw = m.yaw;
  v.tan_half_width = std::min(k.cx, k.width - 1 - k.cx) / k.fx;
  v.near = std::max(o.min_depth, render::fullBandDistance(k, m, o.z_min, o.z_max));
  return v;
}

}  // namespace

DepthStopCheck::DepthStopCheck(double length, double width, const DepthStopOptions& options)
    : half_length_(0.5 * length), half_width_(0.5 * width), options_(options) {}

void DepthStopCheck::addFrame(const render::RgbdFrame& frame, const Pose2& odometry) {
  if (!options_.enabled) return;
  const render::PinholeIntrinsics& k = frame.intrinsics;
  if (frame.depth_mm.size() != std::size_t(k.width) * std::size_t(k.height) || !(k.fx > 0) || !(k.fy > 0)) return;
  const render::Pose3& o = frame.sensor_on_car;
  const double cs = std::cos(odometry.theta), sn = std::sin(odometry.theta);
  const ViewRegion view = viewRegion(frame, options_);
  // The kept points this frame sees itself go (it measures them again); the others stay a while.
  std::size_t kept = 0;
  for (const Seen& s : seen_) {
    if (frame.timestamp - s.t > options_.memory) continue;
    const Vec2 d = s.p - odometry.position();
    const Vec2 car{cs * d.x + sn * d.y, -sn * d.x + cs * d.y};
    if (view.contains(car)) continue;
    seen_[kept++] = s;
  }
  seen_.resize(kept);
  // The camera's axes in the car's frame (its mount is its pose on the car), then the odometry's.
  const render::OpticalAxes a = render::opticalAxes(o);
  const int stride = options_.pixel_stride;
  for (int r = 0; r < k.height; r += stride) {
    const double y = (r - k.cy) / k.fy;
    for (int c = 0; c < k.width; c += stride) {
      const std::uint16_t mm = frame.depth_mm[std::size_t(r) * std::size_t(k.width) + std::size_t(c)];
      if (mm == 0) continue;
      const double z = mm * 0.001, x = (c - k.cx) / k.fx;
      const double h = o.z + z * (a.forward[2] + x * a.right[2] + y * a.down[2]);
      if (h < options_.z_min || h > options_.z_max) continue;
      const double px = o.x + z * (a.forward[0] + x * a.right[0] + y * a.down[0]);
      const double py = o.y + z * (a.forward[1] + x * a.right[1] + y * a.down[1]);
      if (px <= 0 || px > half_length_ + options_.range) continue;
      seen_.push_back({{odometry.x + cs * px - sn * py, odometry.y + sn * px + cs * py}, frame.timestamp});
    }
  }
  keepOnePerCell();
}

void DepthStopCheck::keepOnePerCell() {
  // In the order kept (older first, this frame's last), a point whose cell holds one already
  // replaces it: the newest point per cell stays, and the order does not depend on the hash.
  cell_slot_.clear();
  std::size_t kept = 0;
  const double inv = 1.0 / options_.point_cell;
  for (std::size_t i = 0; i < seen_.size(); ++i) {
    const auto cx = std::int64_t(std::floor(seen_[i].p.x * inv)), cy = std::int64_t(std::floor(seen_[i].p.y * inv));
    const std::uint64_t key = (std::uint64_t(cx) << 32) ^ (std::uint64_t(cy) & 0xffffffffu);
    const auto [slot, added] = cell_slot_.try_emplace(key, kept);
    seen_[added ? kept++ : slot->second] = seen_[i];
  }
  seen_.resize(kept);
}

double DepthStopCheck::freeDistance(const Pose2& odometry, double v, double omega) const {
  double best = std::numeric_limits<double>::infinity();
  if (!(v > 0)) return best;
  const double w = half_width_ + options_.margin;
  const double curvature = omega / v;
  const bool straight = std::abs(curvature) < kStraight;
  // On an arc of radius R about (0, R) the body sweeps the ring between |R| - w and its front corner's
  // radius; a point in that ring is met after the angle from the car to it, in the direction of travel.
  const double R = straight ? 0.0 : 1.0 / curvature, absR = std::abs(R);
  const double inner = std::max(0.0, absR - w), outer = std::hypot(absR + w, half_length_);
  const double start = std::atan2(-R, 0.0);  // the car's own angle about the centre
  const double cs = std::cos(odometry.theta), sn = std::sin(odometry.theta);
  for (const Seen& s : seen_) {
    const Vec2 d0 = s.p - odometry.position();
    const Vec2 p{cs * d0.x + sn * d0.y, -sn * d0.x + cs * d0.y};  // in the car's frame now
    if (straight) {
      if (std::abs(p.y) <= w && p.x > 0) best = std::min(best, std::max(0.0, p.x - half_length_));
      continue;
    }
    const Vec2 d{p.x, p.y - R};
    const double rho = d.norm();
    if (rho < inner || rho > outer) continue;
    double turn = R > 0 ? std::atan2(d.y, d.x) - start : start - std::atan2(d.y, d.x);
    turn = std::fmod(turn + 4 * kPi, 2 * kPi);
    if (turn > kPi) continue;  // behind the car on its circle: not on the way
    best = std::min(best, std::max(0.0, absR * turn - half_length_));
  }
  return best;
}

double DepthStopCheck::cappedSpeed(const Pose2& odometry, double v, double omega) const {
  if (!options_.enabled || !(v > 0)) return v;
  const double free = freeDistance(odometry, v, omega);
  if (!std::isfinite(free)) return v;
  return std::min(v, stoppingSpeed(free - options_.standoff, options_.deceleration, options_.latency));
}

}  // namespace lightnav::nav
