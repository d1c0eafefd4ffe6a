#include "ipopt_band_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

namespace lightnav::local {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class BandTnlp : public Ipopt::TNLP {
 public:
  BandTnlp(const TebNlp& nlp, const std::vector<double>& start) : nlp_(nlp), start_(start) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = nlp_.variables();
    m = nlp_.constraints();
    nnz_jac = nlp_.jacobianNonZeros();
    nnz_h = 0;  // limited-memory quasi-Newton
    style = TNLP::C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    nlp_.bounds(xl, xu, gl, gu);
    return true;
  }
  bool get_starting_point(Index n, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    std::copy(start_.begin(), start_.begin() + n, x);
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
  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*, Index*,
              Number*) override {
    return false;  // not called with hessian_approximation = limited-memory
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution.assign(x, x + n);
  }
  std::vector<double> solution;

 private:
  const TebNlp& nlp_;
  const std::vector<double>& start_;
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
};

IpoptBandSolver::IpoptBandSolver(const TebOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->app = IpoptApplicationFactory();
  auto& o = *impl_->app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // no banner
  o.SetNumericValue("tol", options.solver_tolerance);
  o.SetNumericValue("constr_viol_tol", options.solver_tolerance);
  o.SetNumericValue("acceptable_tol", 10 * options.solver_tolerance);
  o.SetNumericValue("acceptable_constr_viol_tol", options.solver_tolerance);
  o.SetIntegerValue("max_iter", options.max_iterations);
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetStringValue("mu_strategy", "adaptive");
  o.SetIntegerValue("mumps_mem_percent", 5);
  impl_->app->Initialize();
}

IpoptBandSolver::~IpoptBandSolver() = default;

BandSolve IpoptBandSolver::solve(const TebNlp& nlp, const std::vector<double>& start, bool warm) {
  BandSolve out;
  impl_->app->Options()->SetNumericValue("mu_init", warm ? 1e-3 : 0.1);
  Ipopt::SmartPtr<BandTnlp> tnlp = new BandTnlp(nlp, start);
  Ipopt::ApplicationReturnStatus st = Ipopt::Internal_Error;
  try {
    st = impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
  } catch (const std::exception& e) {
    out.status = std::string("Ipopt exception: ") + e.what();
    return out;
  }
  out.x = tnlp->solution;
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics();
  if (IsValid(stats)) out.iterations = stats->IterationCount();
  out.status = statusName(st);
  out.converged = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
  out.infeasible = st == Ipopt::Infeasible_Problem_Detected || st == Ipopt::Restoration_Failed ||
                   st == Ipopt::Maximum_Iterations_Exceeded || st == Ipopt::Search_Direction_Becomes_Too_Small;
  return out;
}

}  // namespace lightnav::local
