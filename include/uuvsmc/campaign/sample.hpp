/// @file
/// One sample of a campaign: the base experiment with the sampled values applied, run online (no log), and its
/// row (docs/campaigns.md "Columns").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/campaign/spec.hpp"

namespace uuvsmc::campaign {

/// The base experiment: the scenario (a built-in name or a file relative to base_dir), vehicles, controller,
/// observer, gains (paper or a file), integrator, attitude, dt, t_end and the noise seed, resolved as `uuvsmc
/// simulate` resolves its options. @throws InputError naming "campaign.base.KEY".
[[nodiscard]] app::Experiment BuildBaseExperiment(const BaseSpec& base, const std::filesystem::path& base_dir);

/// The value of a field in an experiment, in the field's unit (docs/campaigns.md "Field paths"): plant.KEY the
/// factor 1 + r; eta0[i], v_r0[i] in deg (deg/s) for i ≥ 3; a gain factor 1.
[[nodiscard]] double GetFieldValue(const app::Experiment& ex, const FieldPath& field);
/// Sets a field to `value` (its unit as GetFieldValue); a gain factor multiplies `base`'s six entries.
void SetFieldValue(app::Experiment& ex, const FieldPath& field, double value, const app::Experiment& base);

/// The sampled values of sample `index` (vary entries in file order, then sweep entries), index = point × samples
/// + k: vary entry j draws Draw(distribution, base value, seed, k, FieldStream(path)); sweep entry j is
/// points[point][j].
[[nodiscard]] std::vector<double> SampleValues(const CampaignSpec& spec, const app::Experiment& base,
                                               const std::vector<std::vector<double>>& points, std::int64_t index);

/// The experiment of sample `index`: the base with SampleValues applied (the plant factors also in the scenario's
/// plant_perturbation, so the scenario written for a replay holds them). @throws InputError when a value makes
/// the experiment invalid (a factor ≤ 0, a gain out of its range, …).
[[nodiscard]] app::Experiment SampleExperiment(const CampaignSpec& spec, const app::Experiment& base,
                                               const std::vector<double>& values);

/// The column names of a campaign's result table, in order: idx, point, k, one per varied field (its path),
/// status, fail_time, message, fail_state, then the recorded metrics (docs/campaigns.md "Columns").
[[nodiscard]] std::vector<std::string> Columns(const CampaignSpec& spec);
/// The index of the first metric column in Columns(spec).
[[nodiscard]] std::size_t FirstMetricColumn(const CampaignSpec& spec);

/// Theorem 2's certified statement for one experiment (docs/campaigns.md "bound_ok"): per DOF, from |s(0)| ≤ the
/// sample's own |s(0)| (app::InitialSlidingBound), z(0) = 0 and |Γ̇| ≤ Y, s enters Q₃ by T₃ and stays, so
/// |sᵢ(t)| ≤ ultimate_sᵢ for t ≥ T₃,ᵢ.
struct SlidingCertificate {
  /// verify::CertifyTheorem2 proven with T₃ and ultimate_s defined for every DOF (FSTSMC with ESHSMO or no observer).
  bool proven{false};
  Vector6 t3{Vector6::Zero()};          ///< s
  Vector6 ultimate_s{Vector6::Zero()};  ///< m/s, rad/s
};

/// Certifies the experiment's FSTSMC gains by verify::CertifyTheorem2 (no simulation) under the derived defaults
/// of `verify --mode certify` (app::DeriveCertifyDefaults): s0_bound = |s(0)| of the experiment, z0_bound = 0, Y
/// from Theorem 1's GammaDotBound with ESHSMO, verify::kDefaultGammaDotBoundWithoutObserver without an observer.
/// Not proven for another controller or observer, an unbounded Y, or a verdict other than proven. The last result
/// is cached per thread by its inputs (a campaign whose gains and s(0) do not vary certifies once per thread).
[[nodiscard]] SlidingCertificate CertifySliding(const app::Experiment& ex);

/// Runs sample `index` and returns its row as a JSON array in the order of Columns(spec) (numbers round-trip;
/// NaN and undefined values null). Never throws for a failed run or invalid sampled values: those are rows
/// with status "invalid" and the message.
[[nodiscard]] nlohmann::json RunSample(const CampaignSpec& spec, const app::Experiment& base,
                                       const std::vector<std::vector<double>>& points, std::int64_t index);
/// RunSample, and with `envelope` recorded the sample's tracking-error series (campaign/envelope.hpp,
/// EnvelopeSink::Series) in `*series` when the run is ok (left empty otherwise, and without `envelope`); the row
/// is the same as without the series.
[[nodiscard]] nlohmann::json RunSample(const CampaignSpec& spec, const app::Experiment& base,
                                       const std::vector<std::vector<double>>& points, std::int64_t index,
                                       std::vector<float>* series);

}  // namespace uuvsmc::campaign
