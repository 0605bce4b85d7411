/// @file
/// The derivative-free global baseline of the gain synthesis (docs/tuning.md "Global baseline"): particle swarm
/// optimisation (pagmo's `pso_gen`, Debian's libpagmo-dev) on the problem `Tune` solves with Ipopt — the same
/// variables (the free log-gains and m), the same box bounds, the same objective; constraint rows (the tracking
/// objective's performance rows, the audit rows) by a death penalty.
#pragma once

#include <cstdint>

#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::tune {

struct PsoOptions {
  /// Objective evaluations in all (simulations for kTracking): population × (generations + 1), the generations
  /// rounded down; at least two generations' worth.
  int evaluations{2000};
  int population{20};
  std::uint64_t seed{1};  ///< pagmo's seed of the swarm (initial positions, velocities, the random factors)
  /// @throws InputError ("--evaluations", "--population", "--seed") for evaluations < 3·population, a population
  ///         outside [4, 1000] or a seed above 2³² − 1 (pagmo's seeds are 32-bit).
  void Validate() const;
};

/// Fitness of an infeasible point: kPsoInfeasible + its total constraint violation Σ max(0, −gᵣ) (every infeasible
/// point ranks behind every feasible one: the objectives here stay below 10¹⁰ on the box); of a point whose
/// objective is undefined (a failed run): kPsoFailed.
inline constexpr double kPsoInfeasible = 1e10;
inline constexpr double kPsoFailed = 1e12;

/// Minimises the objective of `options` with PSO. The swarm starts at random points of the box with the start (the
/// options' start clipped into the bounds; no projection) as its first particle, evaluates each generation as one
/// batch spread over options.threads threads (each result in its own slot: the result does not depend on the
/// thread count), and returns the best point evaluated; it is re-checked as Tune's (certification, verification,
/// verified). TuneResult::ipopt_status is −1, ipopt_status_text "pso", iterations the generations.
/// Deterministic: the same options and seed give the same result bit for bit.
/// @throws InputError from options.Validate(), pso.Validate(), or a tracking objective whose reference run fails.
[[nodiscard]] TuneResult TuneWithPso(const TuneOptions& options, const PsoOptions& pso,
                                     const ProgressCallback& progress = {});

}  // namespace uuvsmc::tune
