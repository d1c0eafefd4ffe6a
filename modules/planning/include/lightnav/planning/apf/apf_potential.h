#pragma once
// The APF baseline's potential field over a planning problem: Khatib's attractive and repulsive
// potentials (apf_options.h) and their exact gradients at a point.
#include <vector>

#include "lightnav/common/geometry.h"
#include "lightnav/planning/apf/apf_options.h"
#include "lightnav/planning/problem.h"
#include "lightnav/planning/srp.h"

namespace lightnav::planning {

// Distance from p to an obstacle's footprint (0 inside) and the unit direction in which that
// distance grows fastest (outward through the nearest face when p is inside).
struct FootprintDistance {
  double distance = 0;
  Vec2 gradient;
};
FootprintDistance footprintDistance(const MapObstacle& obstacle, const Vec2& p);

struct PotentialSample {
  double u_att = 0, u_rep = 0;  // (m^2)
  Vec2 grad_att, grad_rep;      // (m)
  double potential() const { return u_att + u_rep; }
  Vec2 gradient() const { return grad_att + grad_rep; }
  Vec2 force() const { return gradient() * -1.0; }
};

class ApfPotential {
 public:
  ApfPotential(const ApfOptions& options, const PlanningProblem& problem);
  PotentialSample evaluate(const Vec2& p) const;

 private:
  void addRepulsion(double clearance, const Vec2& grad_clearance, PotentialSample& s) const;
  ApfOptions o_;
  PlanningProblem problem_;
  // Enclosing circles of the footprints: only obstacles whose circle is within r_s + rho0 can repel,
  // so a query looks at nearby obstacles only.
  CircleIndex index_;
  mutable std::vector<int> near_;
};

}  // namespace lightnav::planning
