// The derivative-free global baseline (docs/tuning.md "Global baseline"): pagmo's generational PSO on the problem
// of Tune — the free variables of ProblemSetup, its box bounds, GainProblem's objective, constraint rows by a death
// penalty — each generation evaluated as one batch over threads; the best point re-checked as Tune's.
#include "uuvsmc/tune/pso.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include "gain_problem.hpp"
#include "parallel.hpp"
#include "setup.hpp"
#include "tracking.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/format.hpp"

namespace uuvsmc::tune {
namespace {

/// What every copy of the pagmo problem shares (pagmo copies its user problem): the setup, the map from pagmo's
/// decision vector to the free variables, the threads.
struct SwarmContext {
  ProblemSetup setup;
  std::vector<int> free;  ///< indices of the free variables in x (kVariables)
  int threads{1};
};

/// The penalised objective at x (full vector): the objective where every constraint row holds (to
/// GainProblem::kFeasibilityTolerance), kPsoInfeasible + the total violation where one does not, kPsoFailed where
/// the objective is undefined. A fresh GainProblem per call: its caches are per x, and calls run on several threads.
double Score(const ProblemSetup& setup, const Eigen::VectorXd& x) {
  GainProblem problem(setup);
  double f = 0.0;
  if (!problem.Objective(x, &f) || !std::isfinite(f)) return kPsoFailed;
  if (problem.constraint_count() > 0) {
    Eigen::VectorXd g;
    if (!problem.Constraints(x, &g, nullptr)) return kPsoFailed;
    double violation = 0.0;
    for (Eigen::Index r = 0; r < g.size(); ++r) violation += std::max(0.0, -g[r]);
    if (violation > GainProblem::kFeasibilityTolerance) return kPsoInfeasible + violation;
  }
  return f;
}

Eigen::VectorXd FullVector(const SwarmContext& c, const double* v) {
  Eigen::VectorXd x = c.setup.x_lower;  // the fixed variables (lower = upper)
  for (std::size_t k = 0; k < c.free.size(); ++k) x[c.free[k]] = v[k];
  return x;
}

/// pagmo's user-defined problem: one objective, box bounds, a batch evaluation over threads.
struct SwarmProblem {
  std::shared_ptr<const SwarmContext> context;

  [[nodiscard]] pagmo::vector_double fitness(const pagmo::vector_double& v) const {
    return {Score(context->setup, FullVector(*context, v.data()))};
  }
  [[nodiscard]] pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    const std::size_t n = context->free.size();
    const std::size_t count = dvs.size() / n;
    pagmo::vector_double f(count, 0.0);
    ParallelFor(count, context->threads, [&](std::size_t k) {
      f[k] = Score(context->setup, FullVector(*context, dvs.data() + k * n));  // its own slot: deterministic
    });
    return f;
  }
  [[nodiscard]] std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    pagmo::vector_double lo, hi;
    for (const int j : context->free) {
      lo.push_back(context->setup.x_lower[j]);
      hi.push_back(context->setup.x_upper[j]);
    }
    return {lo, hi};
  }
  [[nodiscard]] std::string get_name() const { return "uuvsmc gain synthesis"; }
};

Eigen::VectorXd Clip(Eigen::VectorXd x, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  for (Eigen::Index j = 0; j < x.size(); ++j) x[j] = std::clamp(x[j], lo[j], hi[j]);
  return x;
}

}  // namespace

void PsoOptions::Validate() const {
  if (population < 4 || population > 1000) {
    throw InputError("--population", std::to_string(population), "an integer in [4, 1000]");
  }
  if (evaluations < 3 * population || evaluations > 10'000'000) {
    throw InputError("--evaluations", std::to_string(evaluations),
                     "an integer in [3 × population, 10000000] (population " + std::to_string(population) + ")");
  }
  if (seed > 0xffffffffULL) throw InputError("--seed", std::to_string(seed), "an integer in [0, 4294967295]");
}

TuneResult TuneWithPso(const TuneOptions& options, const PsoOptions& pso, const ProgressCallback& progress) {
  options.Validate();
  pso.Validate();
  const auto t0 = std::chrono::steady_clock::now();
  const double m_fixed = options.start.m;
  if (!options.free_m && !(m_fixed > 2.0 + options.margins.m)) {
    throw InputError("start.m", FormatValue(m_fixed), "m > 2 + margin (m is fixed; use --free-m to move it)");
  }
  auto context = std::make_shared<SwarmContext>();
  context->setup = BaseSetup(options, m_fixed);
  ProblemSetup& s = context->setup;
  const Eigen::VectorXd x0 = Clip(VariablesOf(options.start), s.x_lower, s.x_upper);
  TuneResult result;
  std::optional<TrackingEvaluator> tracking;
  // The swarm needs no gradient: it sees the exact loop (no smooth surrogate; docs/tuning.md "Smooth surrogate").
  TuneOptions exact_loop = options;
  exact_loop.smoothing = TrackingSmoothing{};
  AttachObjective(exact_loop, x0, &s, &tracking, &result);
  s.threads = 1;  // no nested threads: the swarm's batch is spread instead
  context->threads = options.threads;
  for (int j = 0; j < kVariables; ++j) {
    if (s.x_lower[j] != s.x_upper[j]) context->free.push_back(j);
  }
  result.start = ReturnedGainsOf(x0, options);
  result.objective_start = Score(s, x0);

  const auto generations = static_cast<unsigned>(pso.evaluations / pso.population - 1);
  double best_f = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x = x0;
  if (context->free.empty()) {
    best_f = result.objective_start;
    result.evaluations = 1;
  } else {
    pagmo::problem problem{SwarmProblem{context}};
    const auto size = static_cast<pagmo::population::size_type>(pso.population);
    const auto seed = static_cast<unsigned>(pso.seed);
    pagmo::population pop(problem, pagmo::bfe{}, size, seed);
    {  // the start is the first particle
      pagmo::vector_double v;
      for (const int j : context->free) v.push_back(x0[j]);
      pop.set_xf(0, v, {result.objective_start});
    }
    // One generation per evolve, velocities and local bests kept between them (memory), so that every
    // generation reports progress; pagmo reseeds the algorithm's engine from its seed after each.
    pagmo::pso_gen algorithm(1u, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, true, seed);
    algorithm.set_bfe(pagmo::bfe{});
    const bool time_limited = options.max_time.has_value();
    const std::chrono::steady_clock::time_point deadline =
        t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                 std::chrono::duration<double>(options.max_time.value_or(0.0)));
    for (unsigned g = 1; g <= generations; ++g) {
      pop = algorithm.evolve(pop);
      result.iterations = static_cast<int>(g);
      IterationInfo info;
      info.iteration = static_cast<int>(g);
      info.objective = pop.champion_f()[0];
      info.constraint_violation = info.objective >= kPsoInfeasible ? info.objective - kPsoInfeasible : 0.0;
      info.evaluations = static_cast<int>(pop.get_problem().get_fevals());
      const auto now = std::chrono::steady_clock::now();
      info.elapsed_s = std::chrono::duration<double>(now - t0).count();
      result.history.push_back(info);
      if (progress) progress(info);
      if (time_limited && now >= deadline) {  // TuneOptions::max_time, checked once per generation
        result.time_limit_hit = true;
        break;
      }
    }
    best_f = pop.champion_f()[0];
    best_x = FullVector(*context, pop.champion_x().data());
    result.evaluations = static_cast<int>(pop.get_problem().get_fevals()) + 1;  // + the start's own score
  }
  result.ipopt_status = -1;
  result.ipopt_status_text = "pso";
  // A swarm has no convergence test: it stops when its evaluation budget (or the time limit) is spent, so its
  // outcome is "stopped" and `uuvsmc tune --method pso` exits 1 (docs/tuning.md "Outcomes").
  result.outcome = Outcome::kStopped;
  result.outcome_reason = result.time_limit_hit ? "time limit" : "evaluation budget spent (no convergence test)";
  result.gains = ReturnedGainsOf(best_x, options);
  result.objective_final = best_f;
  result.returned_best_feasible = false;  // no Ipopt iterate: the swarm's best point
  if (tracking) {
    result.tracking_start = tracking->Simulate(result.start);
    result.tracking_final = tracking->Simulate(result.gains);
  }
  result.constraints = ReportConstraints(best_x, options.margins, options.verify.assumptions);
  VerifyReturnedGains(options, &result);
  RecordOutcomeCheck("pso", &result);
  RecordVerifyCheck(options, &result);
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace uuvsmc::tune
