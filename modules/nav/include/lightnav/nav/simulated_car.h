#pragma once
// RobotInterface over the Box2D simulator, with true localisation (`localization = truth`): the
// pose the navigator reads is the simulator's ground truth. Physics runs at its own rate in between
// control cycles; an observer sees every physics step (for ground-truth metrics), the navigator not.
#include <functional>

#include "lightnav/nav/robot_interface.h"
#include "lightnav/sim/simulator.h"

namespace lightnav::nav {

class SimulatedCar : public RobotInterface {
 public:
  SimulatedCar(sim::Simulator& sim, double physics_dt) : sim_(sim), physics_dt_(physics_dt) {}
  RobotState state() override;
  void sendVelocityCommand(double v, double omega) override;
  void waitForNextCycle(double period) override;
  // Called after every physics step.
  void setStepObserver(std::function<void(const sim::Simulator&)> observer) { observer_ = std::move(observer); }

 private:
  sim::Simulator& sim_;
  double physics_dt_;
  std::function<void(const sim::Simulator&)> observer_;
};

}  // namespace lightnav::nav
