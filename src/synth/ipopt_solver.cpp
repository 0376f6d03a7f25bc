// The Ipopt::TNLP adapter (internal, as in Drake): evaluates the whole DesignProblem
// once per new x and serves f, grad f, g and the Jacobian from that cache.
#include <algorithm>
#include <cmath>
#include <mutex>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "modsynth/synth/nlp_solver.hpp"

namespace modsynth::synth {

const char* to_string(NlpStatus status) {
  switch (status) {
    case NlpStatus::Solved: return "solved";
    case NlpStatus::Acceptable: return "acceptable";
    case NlpStatus::Infeasible: return "infeasible";
    case NlpStatus::IterationLimit: return "iteration-limit";
    case NlpStatus::TimeLimit: return "time-limit";
    case NlpStatus::Failed: return "failed";
  }
  return "?";
}

bool NlpOptions::IsValid(std::string* why) const {
  if (max_iterations < 1) return *why = "max_iterations must be >= 1", false;
  if (!(max_seconds > 0.0)) return *why = "max_seconds must be > 0", false;
  if (!(tolerance > 0.0) || !(constraint_tolerance > 0.0)) return *why = "tolerances must be > 0", false;
  return true;
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

class DesignTnlp : public Ipopt::TNLP {
 public:
  DesignTnlp(const DesignProblem& p, const Eigen::VectorXd& x0) : p_(p), ws_(p), x0_(x0) {
    p_.variableBounds(x_lo_, x_hi_);
    p_.constraintBounds(g_lo_, g_hi_);
    p_.jacobianStructure(jrow_, jcol_);
    best_x_ = x0;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = p_.numVariables();
    m = p_.numConstraints();
    nnz_jac = p_.numJacobianNonzeros();
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    Eigen::Map<Eigen::VectorXd>(xl, n) = x_lo_;
    Eigen::Map<Eigen::VectorXd>(xu, n) = x_hi_;
    Eigen::Map<Eigen::VectorXd>(gl, m) = g_lo_;
    Eigen::Map<Eigen::VectorXd>(gu, m) = g_hi_;
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = x0_.cwiseMax(x_lo_).cwiseMin(x_hi_);
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    update(n, x);
    f = ev_.f;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    update(n, x);
    Eigen::Map<Eigen::VectorXd>(g, n) = ev_.grad;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    update(n, x);
    Eigen::Map<Eigen::VectorXd>(g, m) = ev_.g;
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < nele; ++i) iRow[i] = jrow_[i], jCol[i] = jcol_[i];
      return true;
    }
    update(n, x);
    Eigen::Map<Eigen::VectorXd>(values, nele) = ev_.jac;
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    best_x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    objective_ = obj_value;
  }

  const Eigen::VectorXd& solution() const { return best_x_; }
  double objective() const { return objective_; }

 private:
  void update(Index n, const Number* x) {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    if (have_ && xv == cached_x_) return;
    cached_x_ = xv;
    p_.evaluate(cached_x_, ws_, ev_);
    have_ = true;
  }

  const DesignProblem& p_;
  ProblemWorkspace ws_;
  Eigen::VectorXd x0_, x_lo_, x_hi_, g_lo_, g_hi_, cached_x_, best_x_;
  std::vector<int> jrow_, jcol_;
  DesignProblem::Evaluation ev_;
  bool have_ = false;
  double objective_ = 0.0;
};

NlpStatus mapStatus(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return NlpStatus::Solved;
    case Ipopt::Solved_To_Acceptable_Level: return NlpStatus::Acceptable;
    case Ipopt::Infeasible_Problem_Detected: return NlpStatus::Infeasible;
    case Ipopt::Maximum_Iterations_Exceeded: return NlpStatus::IterationLimit;
    case Ipopt::Maximum_CpuTime_Exceeded: return NlpStatus::TimeLimit;
    default: return NlpStatus::Failed;
  }
}

std::mutex& ipoptLock() {
  static std::mutex lock;  // MUMPS keeps global state
  return lock;
}

}  // namespace

NlpResult solveNlp(const DesignProblem& problem, const Eigen::VectorXd& x0, const NlpOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("NlpOptions: " + why);
  Ipopt::SmartPtr<DesignTnlp> tnlp = new DesignTnlp(problem, x0);
  std::lock_guard<std::mutex> guard(ipoptLock());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto opt = app->Options();
  opt->SetStringValue("linear_solver", "mumps");
  opt->SetStringValue("hessian_approximation", "limited-memory");
  opt->SetIntegerValue("print_level", options.print_level);
  opt->SetStringValue("sb", "yes");  // no banner
  opt->SetIntegerValue("max_iter", options.max_iterations);
  opt->SetNumericValue("max_cpu_time", options.max_seconds);
  opt->SetNumericValue("tol", options.tolerance);
  opt->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  opt->SetNumericValue("acceptable_constr_viol_tol", options.constraint_tolerance);
  // The objective's scale is the task's weights times path lengths (often 1e3-1e4):
  // scale it to about 1 at the start so `tol` means the same on every task, and stop
  // once it no longer improves; feasibility is checked by the caller either way.
  {
    ProblemWorkspace ws(problem);
    DesignProblem::Evaluation ev0;
    problem.evaluate(x0, ws, ev0);
    opt->SetNumericValue("obj_scaling_factor", 1.0 / std::max(1.0, std::abs(ev0.f)));
  }
  opt->SetNumericValue("acceptable_tol", 1e-2);
  opt->SetIntegerValue("acceptable_iter", 5);
  opt->SetNumericValue("acceptable_obj_change_tol", 1e-4);
  // mu_strategy stays "monotone": "adaptive" took 2-3x longer per solve on our tasks.
  NlpResult out;
  if (app->Initialize() != Ipopt::Solve_Succeeded) return out;
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(tnlp);
  out.ipopt_status = static_cast<int>(status);
  out.status = mapStatus(status);
  out.x = tnlp->solution();
  out.objective = tnlp->objective();
  if (Ipopt::IsValid(app->Statistics())) out.iterations = app->Statistics()->IterationCount();
  return out;
}

}  // namespace modsynth::synth
