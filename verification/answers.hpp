/// @file
/// The committed answer file of the reproduction (verification/answers/reproduction.json): every cell of Tables 2
/// and 3 computed by uuvsmc_generate_answers with a tighter, different integrator than `uuvsmc reproduce` uses, and
/// the helpers the generator, the answer test and the tolerance sweep share.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "uuvsmc/app/reproduce.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/metrics/metrics.hpp"

namespace uuvsmc::verification {

/// Where the committed answers live (UUVSMC_SOURCE_DIR is defined for every verification target).
inline std::filesystem::path AnswerFilePath() {
  return std::filesystem::path(UUVSMC_SOURCE_DIR) / "verification" / "answers" / "reproduction.json";
}

/// The command that regenerates the answer file, run from the repository root (written into the file).
inline constexpr const char* kGenerateCommand =
    "cmake --build build --target uuvsmc_generate_answers && "
    "build/verification/uuvsmc_generate_answers verification/answers/reproduction.json";

/// The generator's method: fixed-step RK4 with this many steps per 1 ms control period (h = 50 µs; in paper-s2 each
/// 0.1 ms observer sub-interval takes two 50 µs steps). A different method from the reproduction's default
/// (CVODE Adams, rtol 1e-8) and ≈ 10⁴ times more accurate: RK4's global error is O(h⁴).
inline constexpr int kAnswerRk4Substeps = 20;
/// Its cross-check, recorded in the file: CVODE Adams at these tolerances.
inline constexpr double kCrosscheckRtol = 1e-11;
inline constexpr double kCrosscheckAtol = 1e-13;

/// The kinds of table cell, which differ in how an integrator error reaches them.
enum class CellKind { kTrackingRmse, kConvergenceTime, kSteadyState, kObserverRmse };

inline CellKind KindOf(const std::string& metric) {
  if (metric == "RMSE" || metric == "RMSE tracking") return CellKind::kTrackingRmse;
  if (metric == "convergence time (s)") return CellKind::kConvergenceTime;
  if (metric == "steady-state error") return CellKind::kSteadyState;
  return CellKind::kObserverRmse;
}

inline const char* ToString(CellKind k) {
  switch (k) {
    case CellKind::kTrackingRmse:
      return "tracking RMSE";
    case CellKind::kConvergenceTime:
      return "convergence time";
    case CellKind::kSteadyState:
      return "steady-state error";
    case CellKind::kObserverRmse:
      return "observer RMSE";
  }
  return "?";
}

/// A cell's key: "2|RMSE|FSTSMC|x".
inline std::string CellKey(const std::string& table, const std::string& metric, const std::string& method,
                           const std::string& dof) {
  return table + "|" + metric + "|" + method + "|" + dof;
}

struct AnswerCell {
  std::string key;
  std::string table, metric, method, dof, run_id;
  double paper{0.0};
  std::optional<double> value;
  std::optional<double> crosscheck;  ///< the same cell by the generator's second method (CVODE rtol 1e-11)
};

/// The run of the reproduction plan a cell comes from (its id names the output folder of `uuvsmc reproduce`).
inline std::string RunIdOf(const std::string& method, const std::string& table) {
  if (table == "2") return method == "FSTSMC" ? "s1-fstsmc" : "s1-stismc";
  return method == "ESHSMO-FSTSMC" ? "s2-eshsmo" : "s2-ffteso";
}

/// The cells of a reproduction in a flat list (same order as app::Reproduction::cells).
inline std::vector<AnswerCell> CellsOf(const app::Reproduction& r) {
  std::vector<AnswerCell> out;
  for (const app::TableCell& c : r.cells) {
    AnswerCell a;
    a.table = c.table;
    a.metric = c.metric;
    a.method = c.method;
    a.dof = kDofNames[c.dof];
    a.key = CellKey(a.table, a.metric, a.method, a.dof);
    a.run_id = RunIdOf(a.method, a.table);
    a.paper = c.paper;
    a.value = c.ours;
    out.push_back(a);
  }
  return out;
}

/// Whether a cell's value is a statistic of ESHSMO's sign switching in the loop (paper-s2, ESHSMO-FSTSMC): the
/// steady-state error there is the mean of a tracking error of ~1e-4 whose chattering component any perturbation
/// of the switching sequence reshuffles, so it does not converge with the integrator tolerance (the sweep: spread
/// ≈ 1e-6 at rtol 1e-6, 1e-8 and 1e-10 alike). The smooth metrics of the same run converge like the others.
inline bool IsSwitchingStatistic(const AnswerCell& c) {
  return c.run_id == "s2-eshsmo" && KindOf(c.metric) == CellKind::kSteadyState;
}

struct Answers {
  nlohmann::json meta;  ///< everything but "cells"
  std::vector<AnswerCell> cells;
  /// The floor for IsSwitchingStatistic cells: ten times the largest spread of those cells between the
  /// generator's two tight methods (RK4 20 steps/period and CVODE rtol 1e-11, which agree to ~3e-8 on every smooth
  /// cell): the answers' own irreproducibility, measured independently of the run under test.
  double switching_floor{0.0};
};

/// @throws std::runtime_error when the file is missing or malformed.
inline Answers LoadAnswers(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read answer file " + path.string());
  std::stringstream text;
  text << in.rdbuf();
  nlohmann::json j = nlohmann::json::parse(text.str());
  Answers a;
  for (const auto& c : j.at("cells")) {
    AnswerCell cell;
    cell.table = c.at("table").get<std::string>();
    cell.metric = c.at("metric").get<std::string>();
    cell.method = c.at("method").get<std::string>();
    cell.dof = c.at("dof").get<std::string>();
    cell.run_id = c.at("run").get<std::string>();
    cell.key = CellKey(cell.table, cell.metric, cell.method, cell.dof);
    cell.paper = c.at("paper").get<double>();
    if (!c.at("value").is_null()) cell.value = c.at("value").get<double>();
    if (!c.at("crosscheck_value").is_null()) cell.crosscheck = c.at("crosscheck_value").get<double>();
    if (IsSwitchingStatistic(cell) && cell.value && cell.crosscheck) {
      a.switching_floor = std::max(a.switching_floor, 10.0 * std::fabs(*cell.value - *cell.crosscheck));
    }
    a.cells.push_back(cell);
  }
  j.erase("cells");
  a.meta = j;
  return a;
}

/// |a − b| for two optional values: 0 when both are absent, +∞ when only one is.
inline double AbsDifference(const std::optional<double>& a, const std::optional<double>& b) {
  if (!a && !b) return 0.0;
  if (!a || !b) return INFINITY;
  return std::fabs(*a - *b);
}

/// The largest absolute and relative differences per cell kind between two cell lists (same order).
struct KindDistance {
  double max_abs{0.0};
  double max_rel{0.0};
  std::string worst_key;
};

inline std::array<KindDistance, 4> Distances(const std::vector<AnswerCell>& a, const std::vector<AnswerCell>& b) {
  std::array<KindDistance, 4> d{};
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    auto& k = d[static_cast<std::size_t>(KindOf(a[i].metric))];
    const double abs = AbsDifference(a[i].value, b[i].value);
    const double rel = (a[i].value && *a[i].value != 0.0) ? abs / std::fabs(*a[i].value) : abs;
    if (abs > k.max_abs) {
      k.max_abs = abs;
      k.worst_key = a[i].key;
    }
    k.max_rel = std::max(k.max_rel, rel);
  }
  return d;
}

/// Allowed |ours − answer| for one cell when ours was integrated with local error tolerance rtol·|y| + atol (CVODE;
/// the answers' own error is ≥ 100 times smaller, see "crosscheck" in the file).
///
/// State error. CVODE keeps the local error of each step below rtol·|y| + atol. The plant is integrated over one
/// control period at a time, and the closed loop forgets a state perturbation at its slowest rate λ = 1 1/s (the
/// sliding surfaces ė + C_s e with C_s = 1, STISMC's Λ ≥ 1; the s-dynamics are faster: K₁⌈s⌋^(2/3)), i.e. after
/// 1/(λΔt) = 1000 periods. The accumulated error is then at most 1000 local tolerances:
///   positions: (rtol·13 m + atol)·1000 (|η| ≤ 13 m: z reaches 7.5 m at 150 s, the helix radius is 5 m);
///   angles:    (rtol·0.035 rad + atol)·1000 (|φ|, |θ|, |ψ| ≤ 2° = 0.035 rad after the start), in degrees.
/// For rtol 1e-8, atol 1e-10: 1.3e-4 m and 4.5e-7 rad = 2.6e-5 deg.
/// switching_floor: Answers::switching_floor, the lower bound for IsSwitchingStatistic cells.
inline double Tolerance(const AnswerCell& answer, double rtol, double atol, double switching_floor) {
  constexpr double kPeriodsPerTimeConstant = 1000.0;  // 1 / (λ Δt), λ = 1 1/s, Δt = 1 ms
  constexpr double kRadToDeg = 57.29577951308232;
  const int dof = answer.dof == "x" ? 0 : answer.dof == "y" ? 1 : answer.dof == "z" ? 2 : 3;
  const bool angle = dof >= 3;
  const double state = angle ? (rtol * 0.035 + atol) * kPeriodsPerTimeConstant * kRadToDeg
                             : (rtol * 13.0 + atol) * kPeriodsPerTimeConstant;  // m or deg
  const double value = answer.value ? std::fabs(*answer.value) : 0.0;
  switch (KindOf(answer.metric)) {
    case CellKind::kTrackingRmse:
    case CellKind::kSteadyState:
      // |RMSE(e) − RMSE(e')| ≤ RMS(e − e') ≤ max|e − e'| (Minkowski); the steady-state error is a mean of e over
      // the last half of the run: |Δ| ≤ max|e − e'| too. Both at most the state error bound.
      return IsSwitchingStatistic(answer) ? std::max(state, switching_floor) : state;
    case CellKind::kConvergenceTime: {
      // The last exit from the band b (the reproduction's default, 5 %) moves by δ/|ė| ≤ δ/(λ·b·|e(0)|) (near the
      // band |ė| ≈ λ|e|), plus one 1 ms sample of quantisation; |e(0)| of paper-s1/s2: 5, 3, 0.5 m, 2°
      // (η(0) − η_d(0)).
      constexpr double kE0[4] = {5.0, 3.0, 0.5, 2.0};
      const double band = uuvsmc::metrics::MetricsOptions{}.settling_band;
      return 1e-3 + state / (1.0 * band * kE0[dof]) + 1e-9;
    }
    case CellKind::kObserverRmse:
      // ESHSMO's and FFTESO's sign terms switch on the discrete observer samples: a state perturbation flips
      // individual switchings, so the observation error differs sample by sample while its RMS, an average over
      // 1.5 million observer steps, does not; allowed: 1 % of the value.
      return 1e-2 * value;
  }
  return 0.0;
}

}  // namespace uuvsmc::verification
