/// @file
/// `uuvsmc reproduce`: the paper's simulation scenarios and pool analogues, with Tables 2 and 3 printed in the
/// paper's layout — the published value, ours, and the relative difference in each cell [Paper, Sec. 5].
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "uuvsmc/app/experiment.hpp"

namespace uuvsmc::app {

/// One run of the reproduction: an id (also its output folder), the experiment and its result.
struct ReproductionRun {
  std::string id;
  Experiment experiment;
  ExperimentResult result;
};

/// One cell of a published table beside ours.
struct TableCell {
  std::string table;   ///< "2" or "3"
  std::string metric;  ///< e.g. "RMSE", "convergence time (s)"
  std::string method;  ///< e.g. "FSTSMC", "ESHSMO-FSTSMC"
  int dof{0};
  double paper{0.0};
  std::optional<double> ours;  ///< nullopt when not defined (e.g. never settled) or the run failed
  [[nodiscard]] std::optional<double> RelativeDifference() const;  ///< (ours − paper)/|paper|
};

struct Reproduction {
  std::vector<ReproductionRun> runs;
  std::vector<TableCell> cells;
};

/// Called before run `index` (0-based) of `count` starts (the progress of `uuvsmc reproduce`).
using ReproduceProgress = std::function<void(std::size_t index, std::size_t count, const ReproductionRun& run)>;

struct ReproduceOptions {
  bool quick{false};  ///< 20 s horizons: a smoke run, not comparable to the paper
  sim::IntegratorKind integrator{sim::IntegratorKind::kCvode};
  ReproduceProgress progress;  ///< empty: none
};

/// The experiments of the reproduction, in order: paper-s1 FSTSMC and STISMC; paper-s1-noise FSTSMC;
/// paper-s2 ESHSMO-FSTSMC and FFTESO-FSTSMC; pool-heading-depth FSTSMC; pool-station-keeping ESHSMO-FSTSMC.
[[nodiscard]] std::vector<ReproductionRun> ReproductionPlan(const ReproduceOptions& options);

/// Runs the plan and fills the table cells.
[[nodiscard]] Reproduction RunReproduction(const ReproduceOptions& options);

/// Runs a given plan (e.g. ReproductionPlan() with other integrator settings or readings, as the answer-file
/// generator and the sensitivity study in verification/ do) and fills the table cells of the runs it contains.
[[nodiscard]] Reproduction RunPlan(std::vector<ReproductionRun> plan, const ReproduceProgress& progress = {});

/// Tables 2 and 3 in the paper's layout plus the pool and noise summaries, as text.
[[nodiscard]] std::string FormatTables(const Reproduction& r);
[[nodiscard]] std::string TablesCsv(const Reproduction& r);
[[nodiscard]] std::string TablesJson(const Reproduction& r);

}  // namespace uuvsmc::app
