/// @file
/// A campaign file (docs/campaigns.md): a base experiment, a number of samples, a seed, the fields that vary with
/// their distributions, the sweep grids crossed with the samples, and the metrics recorded per sample.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace uuvsmc::campaign {

/// What a field path addresses in the base experiment (docs/campaigns.md "Field paths").
enum class FieldKind {
  kPlant,           ///< plant.KEY: the factor 1 + r of model::VehiclePerturbation's field KEY (base 1 + r of the scenario)
  kCurrent,         ///< current.KEY[i]: Signal6 KEY (offset, amplitude, frequency, phase, phase2) of the current
  kDisturbance,     ///< disturbance.KEY[i]: the same of the disturbance
  kEta0,            ///< eta0[i]: η(0), m for i < 3, deg for i ≥ 3
  kVr0,             ///< v_r0[i]: v_r(0), m/s for i < 3, deg/s for i ≥ 3
  kControllerGain,  ///< gains.controller.KEY[i] or .KEY (a scalar; a per-DOF key without index: a factor on all six)
  kObserverGain,    ///< gains.observer.KEY (or KEY[i] for a per-DOF field)
  kNoiseSeed,       ///< noise.seed: the measurement-noise seed (distribution per_sample only)
};

struct FieldPath {
  std::string path;  ///< as written (also the column name)
  FieldKind kind{FieldKind::kEta0};
  std::string key;   ///< plant/current/disturbance/gain key; empty for eta0, v_r0, noise.seed
  int index{-1};     ///< the DOF 0…5, or −1 (no index)
  bool factor{false};  ///< a per-DOF gain without index: the value multiplies all six entries (base 1)
};

enum class DistributionKind { kUniform, kNormal, kRelativeUniform, kRelativeNormal, kLogUniform, kPerSample };

/// One distribution: uniform [a, b]; normal {mean a, std b}; relative_uniform a (v₀(1 + a(2u − 1)));
/// relative_normal a (v₀(1 + a z)); log_uniform [a, b]; per_sample (a 64-bit seed, noise.seed only).
struct Distribution {
  DistributionKind kind{DistributionKind::kUniform};
  double a{0.0};
  double b{0.0};
};

enum class GridKind { kGrid, kLogGrid, kList, kLatinHypercube };

/// One sweep axis: grid [a, b, n] (a + (b − a) j/(n − 1); n = 1: a), log_grid [a, b, n] (geometric), list […],
/// latin_hypercube [a, b, n] (every latin_hypercube axis of a campaign shares n and forms one joint design).
struct Grid {
  GridKind kind{GridKind::kGrid};
  double a{0.0};
  double b{0.0};
  int n{0};
  std::vector<double> values;  ///< kList
};

struct VaryEntry {
  FieldPath field;
  Distribution distribution;
};

struct SweepEntry {
  FieldPath field;
  Grid grid;
};

/// campaign.base: the experiment every sample starts from (the words of `uuvsmc simulate`'s options).
struct BaseSpec {
  std::string scenario;       ///< a built-in scenario name or a YAML file (relative to the campaign file)
  std::string vehicle;        ///< empty: the scenario's, else paper
  std::string plant_vehicle;  ///< empty: the nominal vehicle
  std::string controller;     ///< empty: the scenario's
  std::string observer;       ///< empty: the scenario's
  std::string gains;          ///< empty or "paper": the paper's gains; else a gains YAML file
  std::string integrator{"cvode"};
  std::string attitude{"euler"};
  std::optional<double> dt;
  std::optional<double> t_end;
  std::uint64_t noise_seed{1};  ///< the measurement-noise seed unless noise.seed varies
};

/// The metrics a campaign can record (the `record` list), in their column order.
[[nodiscard]] const std::vector<std::string>& RecordNames();

struct CampaignSpec {
  std::string name;
  BaseSpec base;
  std::int64_t samples{0};
  std::uint64_t seed{0};
  std::vector<VaryEntry> vary;
  std::vector<SweepEntry> sweep;
  std::vector<std::string> record;   ///< in the order of RecordNames()
  std::filesystem::path base_dir;    ///< the campaign file's folder (relative files are read from there)
  /// The campaign as canonical JSON (sorted keys, every default filled in, numbers in shortest round-trip form).
  std::string canonical;
  /// SHA-256 (hex) of `canonical` and of the contents of the files it names (scenario, gains, vehicles).
  std::string hash;

  [[nodiscard]] bool records(const std::string& name) const;
  /// Points of the sweep (the product of the grid sizes, a joint latin hypercube counting once); 1 without one.
  [[nodiscard]] std::int64_t points() const;
  /// points() × samples: the sample indices are 0 … total() − 1, index = point × samples + k.
  [[nodiscard]] std::int64_t total() const { return points() * samples; }
};

/// Largest number of samples (points × samples) of one campaign.
inline constexpr std::int64_t kMaxCampaignSamples = 100'000'000;

/// Parses a campaign file's text. `base_dir` is the folder relative files are read from.
/// @throws InputError naming the key (e.g. "campaign.vary.eta0[7]") with the value and what is allowed: an unknown
///         or duplicate key, an unknown field path (listing the allowed ones), bad distribution or grid parameters,
///         samples ≤ 0, an unknown record name, an unknown base name or an unreadable base file.
[[nodiscard]] CampaignSpec ParseCampaignYaml(const std::string& text, const std::string& source,
                                             const std::filesystem::path& base_dir);
/// Reads the file with io::ReadInputFile (field: what the user wrote, "CAMPAIGN") and parses it.
[[nodiscard]] CampaignSpec LoadCampaignYaml(const std::filesystem::path& path, const std::string& field = "CAMPAIGN");

/// Parses a field path (as `vary`'s and `sweep`'s keys). @throws InputError (field, path, the allowed paths).
[[nodiscard]] FieldPath ParseFieldPath(const std::string& path, const std::string& field,
                                       const std::string& controller, const std::string& observer);

/// SHA-256 of bytes, as 64 lowercase hex digits (OpenSSL's EVP).
[[nodiscard]] std::string Sha256Hex(const std::string& bytes);

}  // namespace uuvsmc::campaign
