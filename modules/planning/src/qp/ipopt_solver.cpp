#include "lightnav/planning/qp/ipopt_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <cmath>

#include "lightnav/ldl/ipopt_linear_solver.h"

namespace lightnav::planning {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// The QP as an Ipopt TNLP: constant Hessian G, constant Jacobian A, bounds as variable bounds.
class QpTnlp : public Ipopt::TNLP {
 public:
  QpTnlp(const QpProblem& p, const std::vector<double>* start) : p_(p), start_(start) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = p_.n;
    m = p_.m;
    nnz_jac = p_.n * p_.m;
    nnz_h = p_.n * (p_.n + 1) / 2;
    style = TNLP::C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index j = 0; j < n; ++j) {
      xl[j] = std::isfinite(p_.lower[j]) ? p_.lower[j] : -2e19;
      xu[j] = std::isfinite(p_.upper[j]) ? p_.upper[j] : 2e19;
    }
    for (Index r = 0; r < m; ++r) {
      gl[r] = -2e19;
      gu[r] = p_.b[r];
    }
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    for (Index j = 0; j < n; ++j) {
      double v = start_ ? (*start_)[j] : 0.0;
      if (std::isfinite(p_.lower[j]) && std::isfinite(p_.upper[j])) v = std::min(std::max(v, p_.lower[j]), p_.upper[j]);
      x[j] = v;
    }
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = p_.objective(std::vector<double>(x, x + p_.n));
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    for (Index i = 0; i < n; ++i) {
      g[i] = p_.c[i];
      for (Index j = 0; j < n; ++j) g[i] += p_.G[i * n + j] * x[j];
    }
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    for (Index r = 0; r < m; ++r) {
      g[r] = 0;
      for (Index j = 0; j < n; ++j) g[r] += p_.A[r * n + j] * x[j];
    }
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index m, Index, Index* iRow, Index* jCol, Number* values) override {
    Index k = 0;
    for (Index r = 0; r < m; ++r)
      for (Index j = 0; j < n; ++j, ++k) {
        if (values) values[k] = p_.A[r * n + j];
        else { iRow[k] = r; jCol[k] = j; }
      }
    return true;
  }
  bool eval_h(Index n, const Number*, bool, Number sigma, Index, const Number*, bool, Index, Index* iRow,
              Index* jCol, Number* values) override {
    Index k = 0;
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j <= i; ++j, ++k) {
        if (values) values[k] = sigma * p_.G[i * n + j];
        else { iRow[k] = i; jCol[k] = j; }
      }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution.assign(x, x + n);
  }
  std::vector<double> solution;

 private:
  const QpProblem& p_;
  const std::vector<double>* start_;
};

}  // namespace

struct IpoptQpSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  std::vector<double> last;
  IpoptQpOptions options;
};

IpoptQpSolver::IpoptQpSolver(const IpoptQpOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  impl_->app = IpoptApplicationFactory();
  auto& o = *impl_->app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetNumericValue("tol", options.tol);
  // Ipopt's "acceptable" exit (tol 1e-6 by default) would end a hard solve early and loosely.
  o.SetNumericValue("acceptable_tol", options.tol);
  o.SetNumericValue("acceptable_constr_viol_tol", options.tol);
  o.SetNumericValue("constr_viol_tol", options.tol);
  o.SetIntegerValue("max_iter", options.max_iter);
  o.SetStringValue("hessian_constant", "yes");
  o.SetStringValue("jac_c_constant", "yes");
  o.SetStringValue("jac_d_constant", "yes");
  o.SetNumericValue("bound_relax_factor", 1e-12);  // default 1e-8 would loosen bounds visibly
  o.SetStringValue("mu_strategy", "adaptive");
  ldl::selectIpoptLinearSolver(o, options.linear_solver);
  impl_->app->Initialize();
}

IpoptQpSolver::~IpoptQpSolver() = default;

QpSolution IpoptQpSolver::solve(const QpProblem& problem) {
  QpSolution sol;
  const bool warm = impl_->options.warm_start && int(impl_->last.size()) == problem.n;
  Ipopt::SmartPtr<QpTnlp> nlp = new QpTnlp(problem, warm ? &impl_->last : nullptr);
  const Ipopt::ApplicationReturnStatus st = impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  sol.z = nlp->solution;
  if (sol.z.size() != std::size_t(problem.n)) sol.z.assign(std::size_t(problem.n), 0.0);
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics();
  if (IsValid(stats)) sol.iterations = stats->IterationCount();
  if (st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level) {
    sol.status = QpStatus::Optimal;
    impl_->last = sol.z;
  } else if (st == Ipopt::Search_Direction_Becomes_Too_Small && problem.maxViolation(sol.z) <= 1e-9) {
    // At a tight tol Ipopt can stall at the optimum itself: a feasible point there is the answer.
    sol.status = QpStatus::Optimal;
    impl_->last = sol.z;
  } else if (st == Ipopt::Infeasible_Problem_Detected || st == Ipopt::Restoration_Failed ||
             st == Ipopt::Search_Direction_Becomes_Too_Small) {
    sol.status = QpStatus::Infeasible;
    sol.detail = "Ipopt status " + std::to_string(int(st));
  } else {
    sol.status = QpStatus::Failed;
    sol.detail = "Ipopt status " + std::to_string(int(st));
  }
  return sol;
}

}  // namespace lightnav::planning
