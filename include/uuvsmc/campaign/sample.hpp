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

/// The certified bound of each DOF's convergence time for an experiment (FSTSMC with ESHSMO: T₀ + T₁ + T₂ + T₃,ᵢ;
/// with no observer: T₃,ᵢ; verify::ComputeTimeBounds at e(0) = η(0) − η_d(0), ė(0) = J(η(0))v_r(0) − η̇_d(0), the
/// vehicle-derived assumptions): nullopt where no bound exists (another controller or observer, a bound not
/// defined).
[[nodiscard]] std::vector<std::optional<double>> CertifiedBounds(const app::Experiment& ex);

/// Runs sample `index` and returns its row as a JSON array in the order of Columns(spec) (numbers round-trip;
/// NaN and undefined values null). Never throws for a failed run or invalid sampled values: those are rows
/// with status "invalid" and the message.
[[nodiscard]] nlohmann::json RunSample(const CampaignSpec& spec, const app::Experiment& base,
                                       const std::vector<std::vector<double>>& points, std::int64_t index);

}  // namespace uuvsmc::campaign
