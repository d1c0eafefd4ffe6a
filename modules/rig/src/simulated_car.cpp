#include "lightnav/rig/simulated_car.h"

#include <cmath>

#include "lightnav/render/renderer.h"

namespace lightnav::rig {

SimulatedCar::SimulatedCar(sim::Simulator& sim, double physics_dt) : sim_(sim), physics_dt_(physics_dt) {}
SimulatedCar::~SimulatedCar() = default;

nav::RobotState SimulatedCar::state() {
  return {sim_.time(), sim_.carPose(), sim_.carSpeed(), sim_.carTurnRate(), true};
}

void SimulatedCar::sendVelocityCommand(double v, double omega) { sim_.setCommand(v, omega); }

void SimulatedCar::attachCamera(std::unique_ptr<render::Renderer> renderer, double rate_hz) {
  renderer_ = std::move(renderer);
  camera_period_ = 1.0 / rate_hz;
  next_frame_t_ = sim_.time();
}

const render::RgbdFrame* SimulatedCar::captureIfDue() {
  if (!renderer_ || sim_.time() + 1e-9 < next_frame_t_) return nullptr;
  next_frame_t_ += camera_period_;
  if (!spare_.empty()) {
    queue_.push_back(std::move(spare_.front()));
    spare_.pop_front();
  } else {
    queue_.emplace_back();
  }
  render::RgbdFrame& f = queue_.back();
  renderer_->render(sim_.carPose(), sim_.time(), frames_++, f);
  if (filter_ && !filter_(f)) {
    ++dropped_;
    spare_.push_back(std::move(queue_.back()));
    queue_.pop_back();
    return nullptr;
  }
  return &f;
}

void SimulatedCar::waitForNextCycle(double period) {
  // A frame due now (the first, at the start time) is taken before the car moves. Rendered after the
  // first physics step of a car turning on the spot, it had shown the tracker, started at the start
  // pose, a view already 0.4 degrees further round: `lightnav map`'s whole map came out rotated by
  // that about the start (docs/mapping.md).
  captureAndObserve(0.0, false);
  const int steps = std::max(1, int(std::lround(period / physics_dt_)));
  for (int i = 0; i < steps; ++i) {
    sim_.step(period / steps);
    captureAndObserve(period / steps, true);
  }
}

void SimulatedCar::captureAndObserve(double dt, bool observeWithoutFrame) {
  const render::RgbdFrame* f = captureIfDue();
  if (observer_ && (f || observeWithoutFrame)) observer_(sim_, dt, f);
  if (f && !queue_frames_) {
    spare_.push_back(std::move(queue_.back()));
    queue_.pop_back();
  }
}

bool SimulatedCar::nextCameraFrame(render::RgbdFrame& out) {
  if (queue_.empty()) return false;
  std::swap(out, queue_.front());
  spare_.push_back(std::move(queue_.front()));
  queue_.pop_front();
  return true;
}

}  // namespace lightnav::rig
