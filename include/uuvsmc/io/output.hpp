/// @file
/// Writing results: trajectory.csv, metrics.json, and atomic file replacement (write to a temporary name in the
/// same directory, then rename), so a failed run never leaves a half-written file or overwrites a good one.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/metrics/metrics.hpp"
#include "uuvsmc/sim/run_types.hpp"

namespace uuvsmc::io {

/// Writes content to path atomically (a temporary path.tmp.PID in the same directory, renamed over path; removed
/// on failure). @throws IoError naming path (not the temporary) with the system's reason when the directory
/// cannot be written, the disk is full, or the rename fails.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& content);

/// CSV of the log, one row per `every` control samples (and always the last). Columns (angles in degrees, with
/// the suffix _deg; everything else SI): t, η, η_d, e, v_r, v_f, v̂_f, τ_MD, τ̂_MD, τ_cmd, τ_applied, u1…u8,
/// saturated_mask. The header row names every column.
[[nodiscard]] std::string TrajectoryCsv(const std::vector<sim::LogRow>& log, int every);

/// Everything a report records besides the metrics: the run's identity and settings.
struct RunDescription {
  std::string scenario;
  std::string controller;
  std::string observer;
  std::string integrator;
  double dt{0.0};
  double t_end{0.0};
  double rtol{0.0};
  double atol{0.0};
  int observer_substeps{1};
  std::uint64_t seed{0};
  std::string gains_yaml;    ///< the gains used, as YAML text
  std::string readings;      ///< the paper readings used (one line each)
};

/// metrics.json in the documented schema (docs/architecture.md), plus "status", "build", "settings",
/// "convergence_time_alt", "final_error" and "observer_error.disturbance_rmse_force". Convergence times that are
/// not defined are null.
[[nodiscard]] std::string MetricsJson(const RunDescription& run, const metrics::RunMetrics& m,
                                      const metrics::MetricsOptions& options, const sim::RunResult& result);

}  // namespace uuvsmc::io
