#include "lightnav/nav/simulated_car.h"

#include <cmath>

namespace lightnav::nav {

RobotState SimulatedCar::state() {
  return {sim_.time(), sim_.carPose(), sim_.carSpeed(), sim_.carTurnRate(), true};
}

void SimulatedCar::sendVelocityCommand(double v, double omega) { sim_.setCommand(v, omega); }

void SimulatedCar::waitForNextCycle(double period) {
  const int steps = std::max(1, int(std::lround(period / physics_dt_)));
  for (int i = 0; i < steps; ++i) {
    sim_.step(period / steps);
    if (observer_) observer_(sim_);
  }
}

}  // namespace lightnav::nav
