#include "uuvsmc/app/reproduce.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "uuvsmc/build_info.hpp"
#include "uuvsmc/core/math.hpp"

namespace uuvsmc::app {
namespace {

// Published values [Paper, Tables 2 and 3], transcribed in docs/equations.md §10. Angles in degrees.
struct PaperRow {
  const char* table;
  const char* metric;
  const char* method;
  const char* run_id;
  std::array<double, 6> values;
};

constexpr PaperRow kPaperRows[] = {
    {"2", "RMSE", "FSTSMC", "s1-fstsmc", {0.6570, 0.3468, 0.0411, 0.1013, 0.1034, 0.1001}},
    {"2", "RMSE", "STISMC", "s1-stismc", {0.6633, 0.3542, 0.0429, 0.1143, 0.1082, 0.0840}},
    {"2", "convergence time (s)", "FSTSMC", "s1-fstsmc", {8.54, 7.36, 4.52, 2.20, 2.38, 3.06}},
    {"2", "convergence time (s)", "STISMC", "s1-stismc", {9.86, 8.34, 5.00, 4.36, 3.54, 1.74}},
    {"2", "steady-state error", "FSTSMC", "s1-fstsmc", {0.0012, -0.00084, -0.00028, 2.7e-5, 1.6e-6, -0.022}},
    {"2", "steady-state error", "STISMC", "s1-stismc", {0.0012, -0.00086, -0.00028, 1.7e-5, -4.5e-5, -0.016}},
    {"3", "RMSE lumped disturbance obs.", "ESHSMO-FSTSMC", "s2-eshsmo", {0.0066, 0.0066, 4.6e-5, 1.1e-4, 2.3e-5, 1.2e-4}},
    {"3", "RMSE lumped disturbance obs.", "FFTESO-FSTSMC", "s2-ffteso", {0.0094, 0.0093, 1.5e-4, 6.0e-4, 6.2e-5, 5.3e-4}},
    {"3", "RMSE current obs.", "ESHSMO-FSTSMC", "s2-eshsmo", {7.9e-4, 0.0023, 0.0014, 0.0035, 8.9e-4, 0.0031}},
    {"3", "RMSE current obs.", "FFTESO-FSTSMC", "s2-ffteso", {7.4e-4, 0.0026, 0.0016, 0.0042, 5.4e-4, 0.0039}},
    {"3", "RMSE tracking", "ESHSMO-FSTSMC", "s2-eshsmo", {0.6417, 0.4050, 0.0440, 0.0686, 0.0926, 0.0984}},
    {"3", "RMSE tracking", "FFTESO-FSTSMC", "s2-ffteso", {0.6427, 0.4075, 0.0447, 0.0958, 0.1047, 0.0975}},
    {"3", "convergence time (s)", "ESHSMO-FSTSMC", "s2-eshsmo", {8.76, 8.22, 5.34, 4.78, 4.82, 4.32}},
    {"3", "convergence time (s)", "FFTESO-FSTSMC", "s2-ffteso", {8.78, 8.26, 5.40, 5.18, 5.00, 4.36}},
    {"3", "steady-state error", "ESHSMO-FSTSMC", "s2-eshsmo", {0.00112, -0.00091, -0.00027, 0.00024, -7.2e-5, -0.019}},
    {"3", "steady-state error", "FFTESO-FSTSMC", "s2-ffteso", {0.00112, -0.00141, -0.00027, -0.00092, 0.00073, -0.021}},
};

const ReproductionRun* FindRun(const std::vector<ReproductionRun>& runs, const std::string& id) {
  for (const ReproductionRun& r : runs) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

std::optional<double> OurValue(const ReproductionRun& run, const std::string& metric, int dof) {
  if (!run.result.run.status.ok()) return std::nullopt;
  const metrics::RunMetrics& m = run.result.metrics;
  if (metric == "RMSE" || metric == "RMSE tracking") return m.tracking.rmse[dof];
  if (metric == "convergence time (s)") return m.tracking.convergence_time[static_cast<std::size_t>(dof)];
  if (metric == "steady-state error") return m.tracking.steady_state_error[dof];
  // Table 3's observation RMSEs fit acceleration (τ_MD) units and, for angles, rad (docs/equations.md §9).
  if (!m.observer) return std::nullopt;
  if (metric == "RMSE lumped disturbance obs.") return m.observer->disturbance_rmse[dof];
  if (metric == "RMSE current obs.") return m.observer->current_rmse[dof];
  return std::nullopt;
}

Experiment Make(const std::string& scenario_name, const std::string& controller, const std::string& observer,
                const ReproduceOptions& options) {
  Experiment ex;
  ex.scenario = scenario::FindBuiltinScenario(scenario_name);
  ex.controller = controller;
  ex.observer = observer;
  ex.options.integrator = options.integrator;
  if (options.quick) ex.scenario.t_end = std::min(ex.scenario.t_end, 20.0);
  return ex;
}

std::string Cell(const TableCell& c) {
  const std::string ours = c.ours ? fmt::format("{:.4g}", *c.ours) : std::string("n/a");
  const auto rel = c.RelativeDifference();
  const std::string rel_text = rel ? fmt::format("{:+.0f}%", 100.0 * *rel) : std::string("");
  return fmt::format("{:>9.4g} {:>9} {:>6}", c.paper, ours, rel_text);
}

}  // namespace

std::optional<double> TableCell::RelativeDifference() const {
  if (!ours || paper == 0.0) return std::nullopt;
  return (*ours - paper) / std::fabs(paper);
}

std::vector<ReproductionRun> ReproductionPlan(const ReproduceOptions& options) {
  std::vector<ReproductionRun> plan;
  plan.push_back({"s1-fstsmc", Make("paper-s1", "fstsmc", "none", options), {}});
  plan.push_back({"s1-stismc", Make("paper-s1", "stismc", "none", options), {}});
  plan.push_back({"s1-noise-fstsmc", Make("paper-s1-noise", "fstsmc", "none", options), {}});
  plan.push_back({"s2-eshsmo", Make("paper-s2", "fstsmc", "eshsmo", options), {}});
  plan.push_back({"s2-ffteso", Make("paper-s2", "fstsmc", "ffteso", options), {}});
  plan.push_back({"pool-heading-depth", Make("pool-heading-depth", "fstsmc", "none", options), {}});
  plan.push_back({"pool-station-keeping", Make("pool-station-keeping", "fstsmc", "eshsmo", options), {}});
  return plan;
}

Reproduction RunReproduction(const ReproduceOptions& options) {
  return RunPlan(ReproductionPlan(options), options.progress);
}

Reproduction RunPlan(std::vector<ReproductionRun> plan, const ReproduceProgress& progress) {
  Reproduction r;
  r.runs = std::move(plan);
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    if (progress) progress(i, r.runs.size(), r.runs[i]);
    r.runs[i].result = RunExperiment(r.runs[i].experiment);
  }
  for (const PaperRow& row : kPaperRows) {
    const ReproductionRun* run = FindRun(r.runs, row.run_id);
    for (int i = 0; i < 6; ++i) {
      TableCell c{row.table, row.metric, row.method, i, row.values[static_cast<std::size_t>(i)], std::nullopt};
      if (run != nullptr) c.ours = OurValue(*run, row.metric, i);
      r.cells.push_back(c);
    }
  }
  return r;
}

std::string FormatTables(const Reproduction& r) {
  std::string out;
  for (const char* table : {"2", "3"}) {
    out += fmt::format("\nTable {} ({}): each cell is  paper | ours | (ours - paper)/|paper|   "
                       "(m for x, y, z; deg for angles{})\n",
                       table, std::string(table) == "2" ? "scenario 1, paper-s1" : "scenario 2, paper-s2",
                       std::string(table) == "3" ? "; observation RMSE in m/s, m/s^2, rad/s, rad/s^2" : "");
    out += fmt::format("{:<30} {:<14}", "metric", "method");
    for (const char* d : kDofNames) out += fmt::format(" | {:^26}", d);
    out += "\n";
    for (std::size_t k = 0; k < r.cells.size(); k += 6) {
      if (r.cells[k].table != table) continue;
      out += fmt::format("{:<30} {:<14}", r.cells[k].metric, r.cells[k].method);
      for (std::size_t i = 0; i < 6; ++i) out += " | " + Cell(r.cells[k + i]);
      out += "\n";
    }
  }
  out += "\nRuns (status, wall time, thrust saturation fraction):\n";
  for (const ReproductionRun& run : r.runs) {
    const auto& res = run.result;
    out += fmt::format("  {:<22} {:<16} {:<8} t_end {:>5} s  wall {:6.2f} s  saturated {:5.3f}", run.id,
                       run.experiment.scenario.name, sim::ToString(res.run.status.code), run.experiment.scenario.t_end,
                       res.run.wall_time_s, res.metrics.thrust.saturation_fraction);
    if (!res.run.status.ok()) out += "  (" + res.run.status.message + ")";
    out += "\n";
  }
  if (const ReproductionRun* pool = FindRun(r.runs, "pool-heading-depth"); pool && pool->result.run.status.ok()) {
    const auto& ss = pool->result.metrics.tracking.steady_state_error;
    out += fmt::format("\nPool E1 analogue (heading 316->300 deg, depth 1.86->2.86 m): steady-state error psi "
                       "{:.3g} deg (paper, hardware: < 0.02), z {:.3g} m (paper: < 0.025)\n",
                       ss[5], ss[2]);
  }
  if (const ReproductionRun* pool = FindRun(r.runs, "pool-station-keeping"); pool && pool->result.run.status.ok()) {
    const auto& log = pool->result.run.log;
    const std::size_t begin = log.size() / 2;
    Vector6 mean_vf = Vector6::Zero();
    Vector6 mean_force = Vector6::Zero();
    const model::Vehicle vehicle(model::VehicleParams::Paper());
    for (std::size_t k = begin; k < log.size(); ++k) {
      mean_vf += log[k].v_f_hat;
      mean_force += vehicle.mass_matrix() * log[k].tau_md_hat;
    }
    mean_vf /= static_cast<double>(log.size() - begin);
    mean_force /= static_cast<double>(log.size() - begin);
    const auto& ss = pool->result.metrics.tracking.steady_state_error;
    out += fmt::format("Pool E2 analogue (station keeping, 0.35 m/s current): steady-state error x {:.3g} m, y {:.3g} "
                       "m (paper, hardware: 0.05 / 0.048); mean u_f estimate {:.4f} m/s (paper: 0.3133, true 0.35); "
                       "mean tau_D estimate x {:.1f} N (paper: 270.5)\n",
                       ss[0], ss[1], mean_vf[0], mean_force[0]);
  }
  return out;
}

std::string TablesCsv(const Reproduction& r) {
  std::string out = "table,metric,method,dof,paper,ours,relative_difference\n";
  for (const TableCell& c : r.cells) {
    const auto rel = c.RelativeDifference();
    out += fmt::format("{},{},{},{},{:.10g},{},{}\n", c.table, c.metric, c.method, kDofNames[c.dof], c.paper,
                       c.ours ? fmt::format("{:.10g}", *c.ours) : std::string(""),
                       rel ? fmt::format("{:.6g}", *rel) : std::string(""));
  }
  return out;
}

std::string TablesJson(const Reproduction& r) {
  nlohmann::json j;
  j["build"] = {{"version", build_info::kVersion}, {"git", build_info::kGitDescribe},
                {"build_type", build_info::kBuildType}, {"compiler", build_info::kCompiler}};
  j["cells"] = nlohmann::json::array();
  for (const TableCell& c : r.cells) {
    const auto rel = c.RelativeDifference();
    j["cells"].push_back({{"table", c.table}, {"metric", c.metric}, {"method", c.method},
                          {"dof", kDofNames[c.dof]}, {"paper", c.paper},
                          {"ours", c.ours ? nlohmann::json(*c.ours) : nlohmann::json(nullptr)},
                          {"relative_difference", rel ? nlohmann::json(*rel) : nlohmann::json(nullptr)}});
  }
  j["runs"] = nlohmann::json::array();
  for (const ReproductionRun& run : r.runs) {
    j["runs"].push_back({{"id", run.id},
                         {"scenario", run.experiment.scenario.name},
                         {"controller", run.experiment.controller},
                         {"observer", run.experiment.observer},
                         {"status", sim::ToString(run.result.run.status.code)},
                         {"t_end", run.experiment.scenario.t_end},
                         {"readings", ReadingsSummary(run.experiment)}});
  }
  return j.dump(2) + "\n";
}

}  // namespace uuvsmc::app
