/// @file
/// Robust gain synthesis (docs/tuning.md "Robust objectives"): the tracking cost J_k of each of N sampled
/// experiments (a campaign file's vary section: plant parameters, current, disturbance, initial state; the
/// nominal model in the controller and the observer, the perturbed plant in the loop), aggregated by a risk
/// measure — the mean, the CVaR_α (Rockafellar–Uryasev epigraph) or the worst case (epigraph) — and minimised
/// with Ipopt over the variables of `Tune` (certify constraint set: bounds only). The samples from a campaign
/// file and their Theorem 2 report: campaign/robust.hpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uuvsmc/model/thrusters.hpp"
#include "uuvsmc/model/vehicle_params.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/tune.hpp"
#include "uuvsmc/verify/verify.hpp"

namespace uuvsmc::tune {

enum class RiskKind {
  kMean,   ///< (1/N) Σ J_k
  kCvar,   ///< CVaR_α: min_t t + Σ (J_k − t)₊ / ((1 − α)N), the mean of the worst (1 − α) fraction
  kWorst,  ///< max_k J_k
};

struct Risk {
  RiskKind kind{RiskKind::kWorst};
  double alpha{0.5};  ///< kCvar: α ∈ (0, 1)
};

/// "mean", "worst" or "cvar:ALPHA" with ALPHA ∈ (0, 1). @throws InputError(field, text, the allowed forms).
[[nodiscard]] Risk ParseRisk(const std::string& text, const std::string& field = "--risk");
[[nodiscard]] std::string ToString(const Risk& risk);

/// The risk measure of the costs computed directly: the mean; the maximum; CVaR_α from the costs sorted
/// decreasingly, J₍₁₎ ≥ J₍₂₎ ≥ …, with β = (1 − α)N: (Σ_{k ≤ ⌊β⌋} J₍ₖ₎ + (β − ⌊β⌋) J₍⌊β⌋+1₎) / β (the value of
/// the Rockafellar–Uryasev minimum for N equally likely outcomes, found without it).
/// @pre costs non-empty.
[[nodiscard]] double RiskOf(const std::vector<double>& costs, const Risk& risk);

/// One sampled experiment: its scenario (current, disturbance, initial state as sampled; the observer in
/// default_observer) and the parameters its plant integrates.
struct RobustSample {
  std::int64_t index{0};  ///< the campaign's sample index
  scenario::Scenario scenario;
  model::VehicleParams plant;
};

/// Per sample: J_k = TrackingCost(terms_k(gains), terms_k(reference), weights) — normalised by that sample's own run
/// with the reference gains (so the reference gains score the sum of the weights on every sample); NaN where a
/// run fails. Runs in parallel over `threads` (results do not depend on it).
/// @throws InputError naming "--robust" when a sample's reference run fails.
[[nodiscard]] std::vector<double> SampleCosts(const std::vector<RobustSample>& samples,
                                              const model::VehicleParams& nominal,
                                              const model::ThrusterLayout& layout, const control::FstsmcGains& gains,
                                              const control::FstsmcGains& reference, const TrackingWeights& weights,
                                              int threads);

struct RobustResult {
  TuneResult tune;  ///< gains, Ipopt's status and counts, the nominal certification (certification, verified)
  Risk risk;
  std::vector<double> costs_start;  ///< J_k at the start
  std::vector<double> costs_final;  ///< J_k at the returned gains
  double risk_start{0.0};           ///< RiskOf(costs_start)
  double risk_final{0.0};           ///< RiskOf(costs_final)
  /// Ipopt's objective at its last iterate: t + Σz_k/((1 − α)N) (CVaR), s (worst), the mean — and the direct risk
  /// of the costs at that iterate's gains (they agree at an optimum of the epigraph).
  double epigraph_last{0.0};
  double risk_last{0.0};
  /// The smooth surrogate Ipopt optimised (options.EffectiveSmoothing(): active with the exact gradient). When
  /// active, costs_start/costs_final and the risks above them are the exact loop's (re-simulated), and the
  /// surrogate's own final costs are kept here; epigraph_last and risk_last stay the surrogate's.
  TrackingSmoothing surrogate;
  std::vector<double> costs_final_surrogate;
  double risk_final_surrogate{0.0};
};

/// Minimises the risk of the samples' costs over the gains (options.objective must be kTracking and
/// options.constraints kCertify; options.scenario, vehicle and layout are the nominal experiment; performance rows
/// are not imposed). Variables: Tune's 31, then s (worst) or t, z₁…z_N (CVaR); rows s − J_k ≥ 0 or
/// z_k + t − J_k ≥ 0. Gradients: forward differences of every J_k (options.fd_step), all N × (1 + free) runs of a
/// point spread over options.threads; with options.EffectiveGradient() kExact one Dual run per sample, on the
/// smooth surrogate of options.EffectiveSmoothing() (every sample's own loop with its plant; docs/tuning.md
/// "Robust objectives"). Returned: the evaluated point (iterates, trials, difference points) with
/// the lowest direct risk, certified for the nominal vehicle by Tune's final check (RunCertify); the samples'
/// vehicles are certified by campaign::CertifyRobustSamples (campaign/robust.hpp).
/// Deterministic, and independent of the thread count.
/// @throws InputError from options.Validate(), for an objective other than tracking or constraints other than
///         certify, empty samples, and as SampleCosts.
[[nodiscard]] RobustResult RobustTune(const TuneOptions& options, const std::vector<RobustSample>& samples,
                                      const Risk& risk, const ProgressCallback& progress = {});

}  // namespace uuvsmc::tune
