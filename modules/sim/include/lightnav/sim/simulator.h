#pragma once
// The simulated car and room: a zero-gravity Box2D 2.4 world (kept out of this header).
// - Walls and static obstacle footprints are static bodies; a table blocks the car over its whole
//   footprint (the car is taller than the space under it).
// - Moving obstacles are kinematic bodies that follow world::Obstacle::centerAt(t).
// - The car is a dynamic body driven by a (v, omega) command with the paper's unicycle kinematics
//   (eq. 1): before each step its velocity is set to v (cos theta, sin theta) and omega. A contact with
//   anything pushes it (Box2D resolves it) and counts as a collision; one the car drove into (its
//   body's speed above kMovingSpeed as the step before the contact left it, not the command) also
//   counts as a collision while moving.
// Ground truth (pose, clearance, contacts) comes from here only; navigation never sees it directly.
#include <memory>
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/world/scenario.h"

namespace lightnav::sim {

class Simulator {
 public:
  // A car slower than this (m/s) stands: a contact beginning then was not driven into.
  static constexpr double kMovingSpeed = 0.05;
  // How far ahead timeToCollision() looks (s).
  static constexpr double kTimeToCollisionHorizon = 5.0;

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
  // Of those, the ones begun while the car moved faster than kMovingSpeed (its measured speed, the
  // magnitude of the Box2D body's velocity after the step before, not the commanded one).
  int collisionsWhileMovingCount() const;
  bool inContact() const;              // touching something now
  // Exact distance (m) from the car's rectangle to the nearest wall or obstacle footprint now.
  double clearance() const;
  // Time (s) until the car's rectangle would touch a wall or obstacle footprint if the car kept its
  // measured forward speed along its heading (no turning) and every moving obstacle its current
  // velocity: 0 when touching now, +infinity when nothing is hit within `horizon_s`.
  double timeToCollision(double horizon_s = kTimeToCollisionHorizon) const;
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

// Time (s) until a car rectangle at `pose`, translating with `velocity` (m/s, world frame), would touch
// a wall or obstacle of `scenario`, each moving obstacle translating with its velocity at time t (its
// path's direction over the next 10 ms); 0 when touching at t, +infinity when nothing is hit within
// `horizon_s`. Exact for the walls; for obstacles by conservative advancement to within 1 mm.
double carTimeToCollision(const world::Scenario& scenario, const Pose2& pose, const Vec2& velocity, double t,
                          double horizon_s);

}  // namespace lightnav::sim
