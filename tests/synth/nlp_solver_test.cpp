// Ipopt on a generated dh task (its generating design and angles are a solution of the
// targets, with a sphere beside the arm): the answer holds every row of the problem,
// and a warm start from an answer stays there.
#include "modsynth/synth/nlp_solver.hpp"

#include <gtest/gtest.h>

#include "modsynth/model/chain_builder.hpp"
#include "modsynth/scene/scene.hpp"
#include "modsynth/synth/candidates.hpp"
#include "modsynth/synth/task_generator.hpp"
#include "modsynth/task/task_reader.hpp"

namespace modsynth::synth {
namespace {

struct GeneratedProblem {
  GeneratorOptions options() {
    GeneratorOptions o;
    o.dof = 3;
    o.points = 4;
    o.spheres = 1;
    o.seed = 1;
    return o;
  }
  GeneratedTask generated = generateDhTask(options(), "nlp");
  task::TaskSpec task = task::readTaskText(generated.yaml, "nlp.yaml");
  Candidate candidate = [&] {
    for (const Candidate& c : enumerateCandidates(task))
      if (c.dof == 3) return c;
    return Candidate{};
  }();
  model::Chain chain = model::buildChain(task.catalog, candidate.modules, candidate.chain_options);
  scene::Scene scene{task};
  constraints::WaypointModel model{chain, task, scene};
  DesignProblem problem{model};
};

TEST(SolveNlp, ItsAnswerHoldsEveryRowAndAWarmStartStaysThere) {
  GeneratedProblem g;
  ASSERT_EQ(g.candidate.dof, 3);
  ProblemWorkspace ws(g.problem);
  const Eigen::VectorXd x0 = g.problem.pathThrough(g.generated.design, g.generated.q);
  const NlpOptions options;
  const run::Termination never;
  const NlpResult cold = solveNlp(g.problem, x0, options, never);
  ASSERT_EQ(cold.status, NlpStatus::Solved) << to_string(cold.status);
  EXPECT_LE(g.problem.maxViolation(cold.x, ws), constraints::kRowSlack);

  // From that answer, cold: the barrier starts at 0.1 and the point is pushed off its
  // active rows, so Ipopt walks back; warm, it starts next to the answer (on this task
  // 41 iterations, then 49 cold and 20 warm). Generator seed 1: from the generating
  // point, whose straight waypoints cut the sphere, Ipopt solved 8 of seeds 1-12
  // (11 with the position rows at half the tolerance); the test is of the answer and
  // the warm start, not of that walk.
  const NlpResult again_cold = solveNlp(g.problem, cold.x, options, never);
  NlpOptions warm_options = options;
  warm_options.warm = true;
  const NlpResult warm = solveNlp(g.problem, cold.x, warm_options, never);
  ASSERT_TRUE(warm.ok()) << to_string(warm.status);
  EXPECT_LE(g.problem.maxViolation(warm.x, ws), constraints::kRowSlack);
  EXPECT_LT(warm.iterations, again_cold.iterations);
  EXPECT_LE(warm.objective, cold.objective * (1.0 + 1e-3) + 1e-9);
}

TEST(SolveNlp, ReportsEveryIterationWithoutChangingTheSolve) {
  GeneratedProblem g;
  const Eigen::VectorXd x0 = g.problem.pathThrough(g.generated.design, g.generated.q);
  const NlpOptions options;
  const run::Termination never;
  const NlpResult quiet = solveNlp(g.problem, x0, options, never);
  int calls = 0;
  const NlpResult reported = solveNlp(g.problem, x0, options, never, [&] { ++calls; });
  EXPECT_EQ(calls, reported.iterations + 1);  // Ipopt reports its start as iteration 0
  EXPECT_EQ(reported.iterations, quiet.iterations);
  EXPECT_EQ(reported.x, quiet.x);
}

}  // namespace
}  // namespace modsynth::synth
