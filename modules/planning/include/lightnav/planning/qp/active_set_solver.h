#pragma once
// Exact dense dual active-set QP solver (Goldfarb & Idnani 1983) for strictly convex QPs of a few
// variables: starts at the unconstrained minimum and adds violated constraints one at a time while
// keeping dual feasibility, so it ends at the exact optimum or proves infeasibility. Each iteration
// works on the small active-set KKT system directly; for the 3-variable CLF-CBF-QP a solve takes a few
// microseconds.
#include "lightnav/planning/qp/qp_problem.h"

namespace lightnav::planning {

class ActiveSetQpSolver : public QpSolver {
 public:
  std::string name() const override { return "active_set"; }
  QpSolution solve(const QpProblem& problem) override;
};

}  // namespace lightnav::planning
