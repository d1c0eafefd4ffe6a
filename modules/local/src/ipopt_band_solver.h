#pragma once
// Runs Ipopt on a TebNlp (private to the module: the only file that includes Ipopt headers).
#include <memory>
#include <string>
#include <vector>

#include "lightnav/local/teb_nlp.h"

namespace lightnav::local {

// Ipopt's multipliers: of the variable bounds (zL, zU) and of the constraints (lambda).
struct Multipliers {
  std::vector<double> zL, zU, lambda;
};

struct BandSolve {
  std::vector<double> x;    // the final iterate (empty if Ipopt produced none)
  Multipliers multipliers;  // at x
  int iterations = 0;
  bool converged = false;   // Ipopt reported an optimal (or acceptable) point
  bool infeasible = false;  // Ipopt gave up on feasibility (infeasible, restoration failed, too many iterations)
  std::string status;       // Ipopt's return status, for messages
};

class IpoptBandSolver {
 public:
  explicit IpoptBandSolver(const TebOptions& options);
  ~IpoptBandSolver();
  // `warm`: the starting point is a previous band's, close to optimal: a small initial barrier.
  // `multipliers` (optional, sized for nlp): the previous solve's, carried over: Ipopt's warm start.
  BandSolve solve(const TebNlp& nlp, const std::vector<double>& start, bool warm,
                  const Multipliers* multipliers = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::local
