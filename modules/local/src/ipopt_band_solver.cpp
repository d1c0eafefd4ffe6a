#include "ipopt_band_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "lightnav/ldl/ipopt_linear_solver.h"

namespace lightnav::local {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class BandTnlp : public Ipopt::TNLP {
 public:
  BandTnlp(const TebNlp& nlp, const std::vector<double>& start, const Multipliers* multipliers, bool exactHessian)
      : nlp_(nlp), start_(start), multipliers_(multipliers), exact_(exactHessian) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = nlp_.variables();
    m = nlp_.constraints();
    nnz_jac = nlp_.jacobianNonZeros();
    nnz_h = exact_ ? nlp_.hessianNonZeros() : 0;
    style = TNLP::C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    nlp_.bounds(xl, xu, gl, gu);
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool initZ, Number* zL, Number* zU, Index m, bool initLambda,
                          Number* lambda) override {
    std::copy(start_.begin(), start_.begin() + n, x);
    if ((initZ || initLambda) && !multipliers_) return false;
    if (initZ) {
      std::copy(multipliers_->zL.begin(), multipliers_->zL.begin() + n, zL);
      std::copy(multipliers_->zU.begin(), multipliers_->zU.begin() + n, zU);
    }
    if (initLambda) std::copy(multipliers_->lambda.begin(), multipliers_->lambda.begin() + m, lambda);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    f = nlp_.objective(x);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    nlp_.objectiveGradient(x, g);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    nlp_.constraintValues(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol, Number* values) override {
    if (values) nlp_.jacobianValues(x, values);
    else nlp_.jacobianStructure(iRow, jCol);
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool, Index, Index* iRow,
              Index* jCol, Number* values) override {
    if (!exact_) return false;  // not called with hessian_approximation = limited-memory
    if (values) nlp_.hessianValues(x, sigma, lambda, values);
    else nlp_.hessianStructure(iRow, jCol);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* zL, const Number* zU, Index m,
                         const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution.assign(x, x + n);
    final.zL.assign(zL, zL + n);
    final.zU.assign(zU, zU + n);
    final.lambda.assign(lambda, lambda + m);
  }
  std::vector<double> solution;
  Multipliers final;

 private:
  const TebNlp& nlp_;
  const std::vector<double>& start_;
  const Multipliers* multipliers_;
  bool exact_;
};

std::string statusName(Ipopt::ApplicationReturnStatus st) {
  switch (st) {
    case Ipopt::Solve_Succeeded: return "solved";
    case Ipopt::Solved_To_Acceptable_Level: return "solved to acceptable level";
    case Ipopt::Infeasible_Problem_Detected: return "infeasible problem detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "search direction too small";
    case Ipopt::Diverging_Iterates: return "diverging iterates";
    case Ipopt::Maximum_Iterations_Exceeded: return "maximum iterations exceeded";
    case Ipopt::Restoration_Failed: return "restoration failed";
    case Ipopt::Error_In_Step_Computation: return "error in step computation";
    case Ipopt::Invalid_Number_Detected: return "invalid number detected";
    default: return "Ipopt status " + std::to_string(int(st));
  }
}

}  // namespace

struct IpoptBandSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  bool exactHessian = true;
};

IpoptBandSolver::IpoptBandSolver(const TebOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->app = IpoptApplicationFactory();
  impl_->exactHessian = options.exact_hessian;
  auto& o = *impl_->app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetNumericValue("tol", options.solver_tolerance);
  o.SetNumericValue("constr_viol_tol", options.solver_tolerance);
  // A band is used as soon as it is feasible (to solver_tolerance) and near stationary (Ipopt's
  // scaled optimality error <= 0.1); the next cycle goes on optimising from it. About a third fewer
  // iterations than 1e-2 after 3 (docs/teb.md, "Ipopt settings").
  o.SetNumericValue("acceptable_tol", 0.1);
  o.SetIntegerValue("acceptable_iter", 1);
  o.SetNumericValue("acceptable_constr_viol_tol", options.solver_tolerance);
  o.SetIntegerValue("max_iter", options.max_iterations);
  o.SetStringValue("hessian_approximation", options.exact_hessian ? "exact" : "limited-memory");
  o.SetStringValue("mu_strategy", "monotone");
  ldl::selectIpoptLinearSolver(o, options.linear_solver);
  // Warm starts: keep the carried-over point and multipliers nearly where they are.
  o.SetNumericValue("warm_start_bound_push", 1e-6);
  o.SetNumericValue("warm_start_bound_frac", 1e-6);
  o.SetNumericValue("warm_start_slack_bound_push", 1e-6);
  o.SetNumericValue("warm_start_slack_bound_frac", 1e-6);
  o.SetNumericValue("warm_start_mult_bound_push", 1e-6);
  impl_->app->Initialize();
}

IpoptBandSolver::~IpoptBandSolver() = default;

BandSolve IpoptBandSolver::solve(const TebNlp& nlp, const std::vector<double>& start, bool warm,
                                 const Multipliers* multipliers) {
  BandSolve out;
  auto& o = *impl_->app->Options();
  o.SetNumericValue("mu_init", multipliers ? 1e-5 : warm ? 1e-3 : 0.1);
  o.SetStringValue("warm_start_init_point", multipliers ? "yes" : "no");
  Ipopt::SmartPtr<BandTnlp> tnlp = new BandTnlp(nlp, start, multipliers, impl_->exactHessian);
  Ipopt::ApplicationReturnStatus st = Ipopt::Internal_Error;
  try {
    st = impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  } catch (const std::exception& e) {
    out.status = std::string("Ipopt exception: ") + e.what();
    return out;
  }
  out.x = tnlp->solution;
  out.multipliers = tnlp->final;
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics();
  if (IsValid(stats)) out.iterations = stats->IterationCount();
  out.status = statusName(st);
  out.converged = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
  out.infeasible = st == Ipopt::Infeasible_Problem_Detected || st == Ipopt::Restoration_Failed ||
                   st == Ipopt::Maximum_Iterations_Exceeded || st == Ipopt::Search_Direction_Becomes_Too_Small;
  return out;
}

}  // namespace lightnav::local
