#pragma once
// The same QP solved by Ipopt (interior point; its KKT systems by lightnav's LDL', or MUMPS). One IpoptApplication is kept alive across
// solves and warm-started from the previous solution when the problem size is unchanged. Slower than
// the active-set solver for tiny QPs (~3 ms a solve on this machine, mostly fixed overhead) but the
// design's named solver, and the cross-check of the exact one.
#include <memory>
#include <string>

#include "lightnav/planning/qp/qp_problem.h"

namespace lightnav::planning {

struct IpoptQpOptions {
  double tol = 1e-13;         // Ipopt "tol": tight, so degenerate optima (a bound barely inactive) agree to 1e-6
  int max_iter = 500;         // Ipopt "max_iter"
  bool warm_start = true;     // start from the previous solution when sizes match
  // Ipopt's linear solver: "ldl", lightnav's sparse LDL' (modules/ldl); "mumps", Ipopt's MUMPS.
  std::string linear_solver = "ldl";
};

class IpoptQpSolver : public QpSolver {
 public:
  explicit IpoptQpSolver(const IpoptQpOptions& options = {});
  ~IpoptQpSolver() override;
  std::string name() const override { return "ipopt"; }
  QpSolution solve(const QpProblem& problem) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lightnav::planning
