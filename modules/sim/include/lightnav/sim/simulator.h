#pragma once
// The simulated car and room: a zero-gravity Box2D 2.4 world (kept out of this header).
// - Walls and static obstacle footprints are static bodies; a table blocks the car over its whole
//   footprint (the car is taller than the space under it).
// - Moving obstacles are kinematic bodies that follow world::Obstacle::centerAt(t).
// - The car is a dynamic body driven by a (v, omega) command with the paper's unicycle kinematics
//   (eq. 1): before each step its velocity is set to v (cos theta, sin theta) and omega. A contact with
//   anything pushes it (Box2D resolves it) and counts as a collision.
// Ground truth (pose, clearance, contacts) comes from here only; navigation never sees it directly.
#include <memory>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/world/scenario.h"

namespace lightnav::sim {

class Simulator {
 public:
  explicit Simulator(const world::Scenario& scenario);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  // The command held until the next call: forward speed v (m/s), turn rate omega (rad/s).
  void setCommand(double v, double omega);
  // Advances the world by dt seconds (one Box2D step).
  void step(double dt);

  double time() const;                 // simulated time (s)
  double commandedSpeed() const;       // the command being applied (m/s)
  double commandedTurnRate() const;    // (rad/s)
  Pose2 carPose() const;               // true pose of the car's midpoint
  double carSpeed() const;             // actual forward speed (m/s)
  double carTurnRate() const;          // actual turn rate (rad/s)
  int collisionCount() const;          // number of contacts begun so far
  bool inContact() const;              // touching something now
  // Exact distance (m) from the car's rectangle to the nearest wall or obstacle footprint now.
  double clearance() const;
  // Footprints of all obstacles at the current time, in scenario order.
  std::vector<OrientedRect> obstacleFootprints() const;
  // Teleports the car (a kidnap, or a reset); keeps the command.
  void setCarPose(const Pose2& pose);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Exact distance from a car rectangle at `pose` to the nearest wall or obstacle of `scenario` at
// time t. Shared by the simulator and by tests that check a path independently.
double carClearance(const world::Scenario& scenario, const Pose2& pose, double t);

}  // namespace lightnav::sim
