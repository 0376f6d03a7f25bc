// The Ipopt::TNLP adapter (internal, as in Drake): evaluates the whole DesignProblem
// once per new x and serves f, grad f, g and the Jacobian from that cache. An exception
// thrown by an evaluation is caught here, kept, and reported as CallbackError (Ipopt
// would otherwise see a plain failure); the run's Termination is polled once per
// iteration through intermediate_callback.
#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "modsynth/synth/lagrangian_hessian.hpp"
#include "modsynth/synth/nlp_solver.hpp"

namespace modsynth::synth {

const char* to_string(NlpStatus status) {
  switch (status) {
    case NlpStatus::Solved: return "solved";
    case NlpStatus::Acceptable: return "acceptable";
    case NlpStatus::Infeasible: return "infeasible";
    case NlpStatus::IterationLimit: return "iteration-limit";
    case NlpStatus::Stopped: return "stopped";
    case NlpStatus::CallbackError: return "callback-error";
    case NlpStatus::Failed: return "failed";
    case NlpStatus::Kept: return "kept";
  }
  return "?";
}

bool NlpOptions::IsValid(std::string* why) const {
  if (max_iterations < 1) return *why = "max_iterations must be >= 1", false;
  if (max_restoration_iterations < 0) return *why = "max_restoration_iterations must be >= 0", false;
  if (!(max_hessian_perturbation > 0.0)) return *why = "max_hessian_perturbation must be > 0", false;
  if (threads < 1) return *why = "threads must be >= 1", false;
  if (!(tolerance > 0.0) || !(constraint_tolerance > 0.0) || !(acceptable_tolerance > 0.0))
    return *why = "tolerances must be > 0", false;
  if (acceptable_iterations < 0 || !(acceptable_objective_change >= 0.0))
    return *why = "acceptable_iterations and acceptable_objective_change must be >= 0", false;
  return true;
}

namespace {

using Ipopt::Index;
using Ipopt::Number;

class DesignTnlp : public Ipopt::TNLP {
 public:
  DesignTnlp(const DesignProblem& p, const Eigen::VectorXd& x0, double tolerance, bool newton, int threads,
             const run::Termination& termination, const std::function<void()>& on_iteration)
      : p_(p), ws_(p), termination_(termination), on_iteration_(on_iteration), tolerance_(tolerance), x0_(x0) {
    if (newton) hessian_.emplace(p, threads);
    p_.variableBounds(x_lo_, x_hi_);
    p_.constraintBounds(g_lo_, g_hi_);
    p_.jacobianStructure(jrow_, jcol_);
    best_x_ = x0;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = p_.numVariables();
    m = p_.numConstraints();
    nnz_jac = p_.numJacobianNonzeros();
    nnz_h = hessian_ ? hessian_->numNonzeros() : 0;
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
    if (!update(n, x)) return false;
    f = ev_.f;
    return true;
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    if (!update(n, x)) return false;
    Eigen::Map<Eigen::VectorXd>(g, n) = ev_.grad;
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    if (!update(n, x)) return false;
    Eigen::Map<Eigen::VectorXd>(g, m) = ev_.g;
    return true;
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* iRow, Index* jCol,
                  Number* values) override {
    if (values == nullptr) {
      for (Index i = 0; i < nele; ++i) iRow[i] = jrow_[i], jCol[i] = jcol_[i];
      return true;
    }
    if (!update(n, x)) return false;
    Eigen::Map<Eigen::VectorXd>(values, nele) = ev_.jac;
    return true;
  }
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda, bool, Index nele,
              Index* iRow, Index* jCol, Number* values) override {
    if (!hessian_) return false;
    if (values == nullptr) {
      for (Index i = 0; i < nele; ++i) iRow[i] = hessian_->rows()[i], jCol[i] = hessian_->cols()[i];
      return true;
    }
    if (!update(n, x)) return false;
    try {
      hessian_->values(cached_x_, ws_, ev_, obj_factor, Eigen::Map<const Eigen::VectorXd>(lambda, m),
                       Eigen::Map<Eigen::VectorXd>(values, nele));
    } catch (const std::exception& e) {
      if (error_.empty()) error_ = e.what();
      return false;
    }
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (on_iteration_) on_iteration_();
    return !termination_.stop();
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj_value, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    best_x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    objective_ = obj_value;
  }

  const Eigen::VectorXd& solution() const { return best_x_; }
  const Eigen::VectorXd& bestFeasible() const { return feasible_x_; }
  double objective() const { return objective_; }
  const std::string& error() const { return error_; }
  bool stopped() const { return stopped_; }

 private:
  // Evaluates at x unless cached; false (and the message kept) when evaluation threw.
  bool update(Index n, const Number* x) {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    if (have_ && xv == cached_x_) return true;
    // A stop refuses the next evaluation: Ipopt then ends within one evaluation, not at
    // the end of an iteration that can take seconds on a large task.
    if (termination_.stop()) return stopped_ = true, false;
    cached_x_ = xv;
    have_ = false;
    try {
      p_.evaluate(cached_x_, ws_, ev_);
    } catch (const std::exception& e) {
      if (error_.empty()) error_ = e.what();
      return false;
    }
    have_ = true;
    const double violation = std::max((g_lo_ - ev_.g).maxCoeff(), (ev_.g - g_hi_).maxCoeff());
    if (violation <= tolerance_ && ev_.f < feasible_f_) feasible_f_ = ev_.f, feasible_x_ = cached_x_;
    return true;
  }

  const DesignProblem& p_;
  ProblemWorkspace ws_;
  std::optional<LagrangianHessian> hessian_;
  const run::Termination& termination_;
  const std::function<void()>& on_iteration_;
  double tolerance_;
  std::string error_;
  Eigen::VectorXd feasible_x_;
  double feasible_f_ = std::numeric_limits<double>::infinity();
  Eigen::VectorXd x0_, x_lo_, x_hi_, g_lo_, g_hi_, cached_x_, best_x_;
  std::vector<int> jrow_, jcol_;
  DesignProblem::Evaluation ev_;
  bool have_ = false;
  bool stopped_ = false;  // an evaluation was refused because the run was stopped
  double objective_ = 0.0;
};

NlpStatus mapStatus(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return NlpStatus::Solved;
    case Ipopt::Solved_To_Acceptable_Level: return NlpStatus::Acceptable;
    case Ipopt::Infeasible_Problem_Detected: return NlpStatus::Infeasible;
    case Ipopt::Maximum_Iterations_Exceeded: return NlpStatus::IterationLimit;
    case Ipopt::User_Requested_Stop: return NlpStatus::Stopped;
    default: return NlpStatus::Failed;
  }
}

std::mutex& ipoptLock() {
  static std::mutex lock;  // MUMPS keeps global state
  return lock;
}

}  // namespace

NlpResult solveNlp(const DesignProblem& problem, const Eigen::VectorXd& x0, const NlpOptions& options,
                   const run::Termination& termination, const std::function<void()>& on_iteration) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("NlpOptions: " + why);
  Ipopt::SmartPtr<DesignTnlp> tnlp =
      new DesignTnlp(problem, x0, options.constraint_tolerance, options.newton, options.threads, termination,
                     on_iteration);
  std::lock_guard<std::mutex> guard(ipoptLock());
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  auto opt = app->Options();
  opt->SetStringValue("linear_solver", "mumps");
  // Our rows and variables are in m and rad with the objective scaled to about 1: MUMPS's
  // own scaling of the KKT matrix cost 15-20 % of the NLP time, with the same statuses and
  // joint counts on the protocol and shipped tasks (bench/README.md, "Newton steps").
  opt->SetIntegerValue("mumps_permuting_scaling", 0);
  opt->SetIntegerValue("mumps_scaling", 0);
  opt->SetStringValue("hessian_approximation", options.newton ? "exact" : "limited-memory");
  // Ipopt raises the Hessian's regularization until the KKT matrix has the right inertia,
  // by default up to 1e20, refactoring each time. Far up the step is a vanishing gradient
  // step: on the rover task every iteration climbed there and the solve failed after 16 s
  // of factorizations (4.5 s capped at 1e10, same outcome). NlpOptions says the cap.
  opt->SetNumericValue("max_hessian_perturbation", options.max_hessian_perturbation);
  opt->SetIntegerValue("print_level", options.print_level);
  opt->SetStringValue("sb", "yes");  // no banner
  opt->SetIntegerValue("max_iter", options.max_iterations);
  opt->SetIntegerValue("max_resto_iter", options.max_restoration_iterations);
  opt->SetNumericValue("tol", options.tolerance);
  opt->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  opt->SetNumericValue("acceptable_constr_viol_tol", options.constraint_tolerance);
  // The objective's scale is the task's weights times path lengths (often 1e3-1e4);
  // feasibility is checked by the caller either way.
  if (options.scale_objective) {
    ProblemWorkspace ws(problem);
    DesignProblem::Evaluation ev0;
    problem.evaluate(x0, ws, ev0);
    opt->SetNumericValue("obj_scaling_factor", 1.0 / std::max(1.0, std::abs(ev0.f)));
  }
  opt->SetNumericValue("acceptable_tol", options.acceptable_tolerance);
  opt->SetIntegerValue("acceptable_iter", options.acceptable_iterations);
  opt->SetNumericValue("acceptable_obj_change_tol", options.acceptable_objective_change);
  if (options.warm) {  // defaults 0.1 and 0.01: a start on its bounds is moved 1 cm in
    for (const char* o : {"bound_push", "bound_frac", "slack_bound_push", "slack_bound_frac"})
      opt->SetNumericValue(o, 1e-6);
  }
  // The adaptive barrier update (Nocedal, Waechter & Waltz): with "monotone" the peg-in-
  // hole task's first design stalled at mu = 0.1 until its 400th iteration, and the rover
  // ended in a failed restoration after 107 s; adaptive solves both (34 iterations; NLP
  // 2.1 s), every NLP of the 95 sweep tasks ends solved, and their times sum 13 % less
  // (median per task unchanged; bench/README.md, "Barrier strategy"). Only the monotone
  // strategy reads mu_init, so a warm start sets none.
  opt->SetStringValue("mu_strategy", "adaptive");
  NlpResult out;
  if (app->Initialize() != Ipopt::Solve_Succeeded) return out;
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(tnlp);
  out.ipopt_status = static_cast<int>(status);
  out.status = !tnlp->error().empty() ? NlpStatus::CallbackError
               : tnlp->stopped()       ? NlpStatus::Stopped
                                       : mapStatus(status);
  out.message = tnlp->error();
  out.x = tnlp->solution();
  out.best_feasible = tnlp->bestFeasible();
  out.objective = tnlp->objective();
  if (Ipopt::IsValid(app->Statistics())) out.iterations = app->Statistics()->IterationCount();
  return out;
}

}  // namespace modsynth::synth
