#pragma once
// Solves a DesignProblem with Ipopt (MUMPS, limited-memory Hessian). The Ipopt adapter
// is internal to src/synth/ipopt_solver.cpp. MUMPS is not thread-safe, so solves are
// serialized by a lock: callers may call this from any thread.
#include <string>

#include <Eigen/Core>

#include "modsynth/synth/design_problem.hpp"

namespace modsynth::synth {

enum class NlpStatus { Solved, Acceptable, Infeasible, IterationLimit, TimeLimit, Failed };
const char* to_string(NlpStatus status);

struct NlpOptions {
  int max_iterations = 400;        ///< Ipopt max_iter
  double max_seconds = 3.0;        ///< Ipopt max_cpu_time; the seeded path is kept if it runs out
  double tolerance = 1e-5;         ///< Ipopt tol (optimality)
  double constraint_tolerance = 1e-7;  ///< Ipopt constr_viol_tol (rows are in m, N m or scaled to 1)
  int print_level = 0;
  bool IsValid(std::string* why) const;
};

struct NlpResult {
  NlpStatus status = NlpStatus::Failed;
  int ipopt_status = 0;  ///< Ipopt's ApplicationReturnStatus, kept beside the mapped one
  Eigen::VectorXd x;
  double objective = 0.0;
  int iterations = 0;
  bool ok() const { return status == NlpStatus::Solved || status == NlpStatus::Acceptable; }
};

NlpResult solveNlp(const DesignProblem& problem, const Eigen::VectorXd& x0, const NlpOptions& options);

}  // namespace modsynth::synth
