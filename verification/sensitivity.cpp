// uuvsmc_sensitivity: how much each reading the paper leaves open moves the cells of Tables 2 and 3.
//
// Re-runs paper-s1 FSTSMC (Table 2, FSTSMC row) under each alternative reading — angle unit of η(0), horizon
// T_end, control period Δt, settling band and convergence-time definition, thruster saturation, thruster-angle
// convention, initial velocity, integrator tolerance, measurement noise — the STISMC row under each STISMC variant,
// and paper-s2 (Table 3) under each v̂̇_f mode and observer rate, and prints markdown tables (docs/reproduction.md).
// Not a ctest gate: it asserts nothing, it measures. Run from the repository root (≈ 90 s Release):
//   cmake --build build --target uuvsmc_sensitivity && build/verification/uuvsmc_sensitivity > out/sensitivity.md
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/build_info.hpp"
#include "uuvsmc/control/gains.hpp"
#include "uuvsmc/core/math.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/model/kinematics.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/sim/closed_loop.hpp"

namespace {

using uuvsmc::Vector6;
using uuvsmc::app::Experiment;
namespace metrics = uuvsmc::metrics;
namespace model = uuvsmc::model;
namespace registry = uuvsmc::registry;
namespace sim = uuvsmc::sim;

// [Paper, Tables 2 and 3] (also in src/app/reproduce.cpp; repeated here so that a row can be printed with its
// relative difference without running the whole reproduction).
constexpr double kPaperRmseS1[6] = {0.6570, 0.3468, 0.0411, 0.1013, 0.1034, 0.1001};
constexpr double kPaperTcS1[6] = {8.54, 7.36, 4.52, 2.20, 2.38, 3.06};
constexpr double kPaperRmseStismc[6] = {0.6633, 0.3542, 0.0429, 0.1143, 0.1082, 0.0840};
constexpr double kPaperTcStismc[6] = {9.86, 8.34, 5.00, 4.36, 3.54, 1.74};
constexpr double kPaperRmseS2[2][6] = {{0.6417, 0.4050, 0.0440, 0.0686, 0.0926, 0.0984},
                                       {0.6427, 0.4075, 0.0447, 0.0958, 0.1047, 0.0975}};
constexpr double kPaperTcS2[2][6] = {{8.76, 8.22, 5.34, 4.78, 4.82, 4.32}, {8.78, 8.26, 5.40, 5.18, 5.00, 4.36}};
constexpr double kPaperDistS2[2][6] = {{0.0066, 0.0066, 4.6e-5, 1.1e-4, 2.3e-5, 1.2e-4},
                                       {0.0094, 0.0093, 1.5e-4, 6.0e-4, 6.2e-5, 5.3e-4}};
constexpr double kPaperCurS2[2][6] = {{7.9e-4, 0.0023, 0.0014, 0.0035, 8.9e-4, 0.0031},
                                      {7.4e-4, 0.0026, 0.0016, 0.0042, 5.4e-4, 0.0039}};

/// One alternative: the experiment, and the thruster layout (the experiment API always uses the paper's).
struct Variant {
  Variant(std::string r, std::string v, Experiment e) : reading(std::move(r)), value(std::move(v)), ex(std::move(e)) {}
  std::string reading;
  std::string value;
  Experiment ex;
  double max_thrust{3600.0};
  bool port_positive{false};  ///< thruster angles positive toward port (mirror of the adopted convention)
};

struct Outcome {
  bool ok{false};
  std::string status;
  metrics::RunMetrics m;
  std::vector<sim::LogRow> log;
};

model::ThrusterLayout Layout(const Variant& v) {
  const model::ThrusterLayout paper = model::ThrusterLayout::Paper();  // alive while its thrusters() span is read
  std::vector<model::Thruster> thrusters(paper.thrusters().begin(), paper.thrusters().end());
  for (auto& t : thrusters) {
    if (v.port_positive) t.direction.y() = -t.direction.y();
    t.min_thrust = -v.max_thrust;
    t.max_thrust = v.max_thrust;
  }
  return model::ThrusterLayout(std::move(thrusters));
}

/// As app::RunExperiment, with the variant's thruster layout.
Outcome Run(const Variant& v, bool keep_log) {
  v.ex.Validate();
  const model::Vehicle vehicle(model::VehicleParams::Paper());
  const model::ThrusterLayout layout = Layout(v);
  sim::RunResult run = registry::RunClosedLoop(v.ex.controller, v.ex.observer, v.ex.gains, v.ex.scenario, vehicle,
                                               layout, v.ex.options);
  Outcome o;
  o.ok = run.status.ok();
  o.status = o.ok ? "ok" : fmt::format("{} at t = {:.3g} s", sim::ToString(run.status.code), run.status.t);
  if (o.ok) {
    o.m.tracking = metrics::ComputeTracking(run.log, v.ex.metrics);
    o.m.thrust = metrics::ComputeThrust(run.log, v.ex.scenario.dt);
    if (v.ex.observer != "none") o.m.observer = metrics::ComputeObserver(run.log, vehicle.mass_matrix());
  }
  if (keep_log) o.log = std::move(run.log);
  return o;
}

Experiment Base(const char* scenario, const char* controller, const char* observer) {
  Experiment ex;
  ex.scenario = uuvsmc::scenario::FindBuiltinScenario(scenario);
  ex.controller = controller;
  ex.observer = observer;
  return ex;
}

std::string Pct(double ours, double paper) {
  return fmt::format("{:+.0f}%", 100.0 * (ours - paper) / std::fabs(paper));
}

std::string WithPct(double ours, double paper) { return fmt::format("{:.4g} ({})", ours, Pct(ours, paper)); }

std::string Opt(const std::optional<double>& v, const double* paper, int i) {
  if (!v) return "never";
  return paper ? WithPct(*v, paper[i]) : fmt::format("{:.4g}", *v);
}

const char* kHeader6 = "x | y | z | φ | θ | ψ";

/// A markdown delimiter row of n columns.
std::string Sep(int n) {
  std::string s = "|";
  for (int i = 0; i < n; ++i) s += "---|";
  return s + "\n";
}

/// Table-2 style rows: RMSE and convergence time (with % against the paper), then steady-state and final errors.
void PrintTable2(const std::string& title, const std::vector<Variant>& variants, const double* paper_rmse,
                 const double* paper_tc, std::vector<Outcome>* keep = nullptr) {
  std::cout << "\n### " << title << "\n\n";
  std::cout << "| reading | value | RMSE " << kHeader6 << " | t_c " << kHeader6 << " | sat. |\n";
  std::cout << Sep(15);
  std::vector<std::string> ss_rows;
  for (const Variant& v : variants) {
    Outcome o;
    try {
      o = Run(v, keep != nullptr);
    } catch (const uuvsmc::InputError& e) {
      o.status = std::string("rejected by the scenario's validation: ") + e.what();
    }
    std::string row = fmt::format("| {} | {} |", v.reading, v.value);
    std::string ss = fmt::format("| {} | {} |", v.reading, v.value);
    if (!o.ok) {
      row += fmt::format(" run failed: {} |", o.status);
      ss += fmt::format(" run failed: {} |", o.status);
    } else {
      const auto& t = o.m.tracking;
      for (int i = 0; i < 6; ++i) row += fmt::format(" {} |", WithPct(t.rmse[i], paper_rmse[i]));
      for (std::size_t i = 0; i < 6; ++i)
        row += fmt::format(" {} |", Opt(t.convergence_time[i], paper_tc, static_cast<int>(i)));
      row += fmt::format(" {:.3f} |", o.m.thrust.saturation_fraction);
      for (int i = 0; i < 6; ++i) ss += fmt::format(" {:.2g} |", t.steady_state_error[i]);
      for (int i = 0; i < 6; ++i) ss += fmt::format(" {:.2g} |", t.final_error[i]);
    }
    std::cout << row << "\n";
    ss_rows.push_back(ss);
    if (keep) keep->push_back(std::move(o));
  }
  std::cout << "\nSteady-state error (mean over the last half) and final error e(T_end), same runs "
               "(m; deg for angles):\n\n";
  std::cout << "| reading | value | ss " << kHeader6 << " | e(T_end) " << kHeader6 << " |\n";
  std::cout << Sep(14);
  for (const std::string& s : ss_rows) std::cout << s << "\n";
}

/// Smallest t_c such that |e(t)| ≤ band·|e(0)| for all t ≥ t_c (adopted: last exit) or the first t with
/// |e(t)| ≤ band·|e(0)| (first entry), from the log (angles in whatever unit: the band is relative).
std::optional<double> Settling(const std::vector<sim::LogRow>& log, int dof, double band, bool first_entry) {
  const double e0 = std::fabs(log.front().error[dof]);
  if (e0 == 0.0) return std::nullopt;
  const double limit = band * e0;
  if (first_entry) {
    for (const sim::LogRow& r : log) {
      if (std::fabs(r.error[dof]) <= limit) return r.t;
    }
    return std::nullopt;
  }
  if (std::fabs(log.back().error[dof]) > limit) return std::nullopt;
  for (std::size_t k = log.size(); k-- > 0;) {
    if (std::fabs(log[k].error[dof]) > limit) return k + 1 < log.size() ? log[k + 1].t : log.back().t;
  }
  return log.front().t;
}

/// The horizon at which the running RMSE of each DOF equals the paper's value (nullopt if never in the log).
std::optional<double> HorizonMatching(const std::vector<sim::LogRow>& log, int dof, double paper_rmse_display,
                                      bool angle) {
  const double scale = angle ? uuvsmc::RadToDeg(1.0) : 1.0;
  double sum = 0.0;
  for (std::size_t k = 0; k < log.size(); ++k) {
    const double e = log[k].error[dof] * scale;
    sum += e * e;
    const double rmse = std::sqrt(sum / static_cast<double>(k + 1));
    if (k > 0 && rmse <= paper_rmse_display) return log[k].t;
  }
  return std::nullopt;
}

void Table3(const std::string& title, const std::vector<std::pair<std::string, std::string>>& labels,
            const std::vector<Experiment>& experiments) {
  std::cout << "\n### " << title << "\n\n";
  std::cout << "| reading | value | scheme | tracking RMSE " << kHeader6 << " | t_c " << kHeader6
            << " | dist. obs. RMSE " << kHeader6 << " | current obs. RMSE " << kHeader6 << " | sat. |\n"
            << Sep(28);
  for (std::size_t n = 0; n < experiments.size(); ++n) {
    Variant v{labels[n].first, labels[n].second, experiments[n]};
    const int s = experiments[n].observer == "eshsmo" ? 0 : 1;
    const Outcome o = Run(v, false);
    std::string row = fmt::format("| {} | {} | {} |", v.reading, v.value, s == 0 ? "ESHSMO" : "FFTESO");
    if (!o.ok) {
      row += fmt::format(" run failed: {} |", o.status);
    } else {
      const auto& t = o.m.tracking;
      for (int i = 0; i < 6; ++i) row += fmt::format(" {} |", WithPct(t.rmse[i], kPaperRmseS2[s][i]));
      for (std::size_t i = 0; i < 6; ++i)
        row += fmt::format(" {} |", Opt(t.convergence_time[i], kPaperTcS2[s], static_cast<int>(i)));
      for (int i = 0; i < 6; ++i)
        row += fmt::format(" {} |", WithPct(o.m.observer->disturbance_rmse[i], kPaperDistS2[s][i]));
      for (int i = 0; i < 6; ++i)
        row += fmt::format(" {} |", WithPct(o.m.observer->current_rmse[i], kPaperCurS2[s][i]));
      row += fmt::format(" {:.3f} |", o.m.thrust.saturation_fraction);
    }
    std::cout << row << std::endl;
  }
}

}  // namespace

int main() {
  const auto start = std::chrono::steady_clock::now();
  std::cout << "## Sensitivity of Tables 2 and 3 to the readings (uuvsmc_sensitivity, build "
            << uuvsmc::build_info::kGitDescribe
            << ")\n\nEach cell: ours (relative difference to the paper). "
               "Adopted reading first in each table. Angles in degrees. sat. = fraction of control samples with "
               "a thruster at ±3600 N. CVODE Adams, rtol 1e-8, atol 1e-10 unless the row says otherwise.\n";

  const Experiment s1 = Base("paper-s1", "fstsmc", "none");

  // 1. Angle unit of η(0) (S6, register 12).
  {
    Variant deg{"η(0) angles", "degrees (adopted)", s1};
    Variant rad{"η(0) angles", "radians: (−2, 2, 2) rad", s1};
    for (int i = 3; i < 6; ++i) rad.ex.scenario.eta0[i] = uuvsmc::RadToDeg(s1.scenario.eta0[i]);  // −2, 2, 2 rad
    // θ = 2 rad = 114.6° lies beyond the ZYX singularity, which the scenario rejects; the same attitude in the
    // regular chart is (φ + π, π − θ, ψ + π) = (π − 2, π − 2, 2 − π) rad = (65.4°, 65.4°, −65.4°).
    Variant rad_eq{"η(0) angles", "radians, as the equivalent (65.4°, 65.4°, −65.4°)", s1};
    rad_eq.ex.scenario.eta0[3] = std::numbers::pi - 2.0;
    rad_eq.ex.scenario.eta0[4] = std::numbers::pi - 2.0;
    rad_eq.ex.scenario.eta0[5] = 2.0 - std::numbers::pi;
    PrintTable2("Angle unit of η(0) — paper-s1, FSTSMC", {deg, rad, rad_eq}, kPaperRmseS1, kPaperTcS1);
  }

  // 2. Horizon (S7, register 13), with the horizon at which each running RMSE equals the paper's.
  {
    std::vector<Variant> vs;
    for (double t : {200.0, 100.0, 150.0, 180.0, 190.0, 250.0, 300.0}) {
      Variant v{"T_end (s)", fmt::format("{:g}{}", t, t == 200.0 ? " (adopted)" : ""), s1};
      v.ex.scenario.t_end = t;
      vs.push_back(v);
    }
    std::vector<Outcome> kept;
    PrintTable2("Horizon T_end — paper-s1, FSTSMC", vs, kPaperRmseS1, kPaperTcS1, &kept);
    const std::vector<sim::LogRow>& log300 = kept.back().log;
    std::cout << "\nHorizon at which the running RMSE equals the paper's value (from the 300 s run):";
    for (int i = 0; i < 6; ++i) {
      const auto t = HorizonMatching(log300, i, kPaperRmseS1[i], i >= 3);
      std::cout << fmt::format(" {} {}", uuvsmc::kDofNames[i], t ? fmt::format("{:.0f} s", *t) : "> 300 s");
      std::cout << (i < 5 ? "," : "\n");
    }
    // 3. Convergence-time definition and band (S12), on the same run at the adopted horizon.
    const std::vector<sim::LogRow>& log_adopted = kept.front().log;
    std::cout << "\n### Convergence-time definition and band — paper-s1, FSTSMC, T_end = 200 s\n\n";
    std::cout << "| definition | band | t_c " << kHeader6 << " |\n" << Sep(8);
    for (bool first : {false, true}) {
      for (double band : {0.05, 0.02, 0.01, 0.1}) {
        std::string row = fmt::format("| {} | {:g} %{} |", first ? "first entry into the band" : "last exit (adopted)",
                                      100.0 * band, (!first && band == 0.05) ? " (adopted)" : "");
        for (int i = 0; i < 6; ++i) row += fmt::format(" {} |", Opt(Settling(log_adopted, i, band, first), kPaperTcS1, i));
        std::cout << row << "\n";
      }
    }
  }

  // 4. Control period Δt (S7).
  {
    std::vector<Variant> vs;
    for (double dt : {1e-3, 5e-4, 2e-3, 5e-3, 1e-2, 2e-2}) {
      Variant v{"Δt (ms)", fmt::format("{:g}{}", 1e3 * dt, dt == 1e-3 ? " (adopted)" : ""), s1};
      v.ex.scenario.dt = dt;
      vs.push_back(v);
    }
    PrintTable2("Control period Δt — paper-s1, FSTSMC", vs, kPaperRmseS1, kPaperTcS1);
  }

  // 5. Thrusters: saturation and angle convention (S4); initial velocity; integrator tolerance; noise.
  {
    std::vector<Variant> vs;
    vs.push_back({"(adopted)", "±3600 N, angles toward starboard, v_r(0) = 0", s1});
    Variant nosat{"thruster saturation", "off", s1};
    nosat.max_thrust = 1e12;
    vs.push_back(nosat);
    Variant port{"thruster angle convention", "positive toward port", s1};
    port.port_positive = true;
    vs.push_back(port);
    Variant nu0{"initial velocity", "ν(0) = J(η(0))⁻¹ η̇_d(0)", s1};
    const auto ref0 = s1.scenario.reference.Evaluate(0.0);
    nu0.ex.scenario.v_r0 = model::JacobianInverse(s1.scenario.eta0) * ref0.eta_d_dot;
    vs.push_back(nu0);
    for (double rtol : {1e-3, 1e-4, 1e-6}) {
      Variant v{"integrator", fmt::format("CVODE rtol {:g}, atol {:g}", rtol, rtol * 1e-2), s1};
      v.ex.options.rtol = rtol;
      v.ex.options.atol = rtol * 1e-2;
      vs.push_back(v);
    }
    Variant noise{"measurement noise", "σ of §5.2 (paper-s1-noise, seed 1)", Base("paper-s1-noise", "fstsmc", "none")};
    vs.push_back(noise);
    Variant noise_t{"measurement noise, T_end = 150 s", "σ of §5.2", noise.ex};
    noise_t.ex.scenario.t_end = 150.0;
    vs.push_back(noise_t);
    PrintTable2("Thrusters, initial velocity, integrator tolerance, noise — paper-s1, FSTSMC", vs, kPaperRmseS1,
                kPaperTcS1);
  }

  // 6. STISMC variant (S13): the STISMC row of Table 2.
  {
    std::vector<Variant> vs;
    const Experiment st = Base("paper-s1", "stismc", "none");
    using V = uuvsmc::control::StismcGains::Variant;
    for (auto [variant, name] : {std::pair{V::kIsm, "ism (adopted)"}, std::pair{V::kReaching, "reaching"},
                                 std::pair{V::kPaperLike, "paper-like"}}) {
      Variant v{"STISMC variant", name, st};
      v.ex.gains.stismc.variant = variant;
      vs.push_back(v);
    }
    PrintTable2("STISMC variant — paper-s1, STISMC row", vs, kPaperRmseStismc, kPaperTcStismc);
  }

  // 7. Table 3: v̂̇_f mode (S9) and observer rate (S7).
  {
    std::vector<std::pair<std::string, std::string>> labels;
    std::vector<Experiment> exps;
    using M = uuvsmc::control::VfDotMode;
    for (const char* obs : {"eshsmo", "ffteso"}) {
      for (auto [mode, name] : {std::pair{M::kFiltered, "filtered, T_f = 0.05 s (adopted)"},
                                std::pair{M::kLiteral, "literal"}, std::pair{M::kOmit, "omit"}}) {
        Experiment ex = Base("paper-s2", "fstsmc", obs);
        ex.gains.fstsmc.vf_dot_mode = mode;
        labels.emplace_back("v̂̇_f in (41)", name);
        exps.push_back(ex);
      }
      Experiment one = Base("paper-s2", "fstsmc", obs);
      one.scenario.observer_substeps = 1;
      labels.emplace_back("observer rate", "1 ms (1 sub-step; adopted 0.1 ms)");
      exps.push_back(one);
      Experiment t150 = Base("paper-s2", "fstsmc", obs);
      t150.scenario.t_end = 150.0;
      labels.emplace_back("T_end (s)", "150 (adopted 200)");
      exps.push_back(t150);
    }
    Table3("v̂̇_f mode, observer rate and horizon — paper-s2 (Table 3)", labels, exps);
  }
  std::cout << fmt::format("\n(wall time {:.0f} s)\n",
                           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}
