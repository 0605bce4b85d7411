// `uuvsmc tune [--objective bound|tracking] [--scenario NAME] [--margin X] [--out FILE] [--max-iter N] [--free-m]
// [--threads N] [--quiet]` (docs/tuning.md): Ipopt gain synthesis under Theorem 2's conditions; the returned point
// is re-checked by verify (controller scope, interval certificate) and written only if it passes.
#include <fmt/format.h>

#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>

#include "cli/commands.hpp"
#include "cli/parse.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/core/types.hpp"
#include "uuvsmc/io/gains_yaml.hpp"
#include "uuvsmc/io/output.hpp"
#include "uuvsmc/io/scenario_yaml.hpp"
#include "uuvsmc/scenario/scenario.hpp"
#include "uuvsmc/tune/tune.hpp"

namespace uuvsmc::cli {

namespace {

std::string G(double x) { return fmt::format("{:.6g}", x); }

std::string Row(const char* name, const Vector6& v) {
  return fmt::format("  {:<3} [{}, {}, {}, {}, {}, {}]\n", name, G(v[0]), G(v[1]), G(v[2]), G(v[3]), G(v[4]),
                     G(v[5]));
}

std::string GainsText(const control::FstsmcGains& g) {
  return fmt::format("  m   {}\n", G(g.m)) + Row("C", g.C) + Row("K1", g.K1) + Row("K2", g.K2) + Row("K3", g.K3) +
         Row("K4", g.K4);
}

/// The gains file of `gains` with a controller section only (no observer section: `simulate --gains` keeps the
/// scenario's observer and `verify --gains` checks it in controller scope), written by io::GainsToYaml.
std::string ControllerOnlyYaml(const control::FstsmcGains& gains) {
  io::GainsFile file;
  file.controller_type = "fstsmc";
  file.fstsmc = gains;
  file.controller_given = true;  // and observer_given false: no observer section
  const std::string text =
      "# uuvsmc tune: FSTSMC gains satisfying Theorem 2's conditions (controller scope)\n" + io::GainsToYaml(file);
  // Round trip: what is written must parse back to exactly these gains, with no observer section.
  const io::GainsFile back = io::ParseGainsYaml(text);
  if (back.observer_given || back.fstsmc.m != gains.m || back.fstsmc.C != gains.C || back.fstsmc.K1 != gains.K1 ||
      back.fstsmc.K2 != gains.K2 || back.fstsmc.K3 != gains.K3 || back.fstsmc.K4 != gains.K4) {
    throw std::runtime_error("the gains YAML does not round-trip");
  }
  return text;
}

std::string TermsLine(const char* label, const tune::TrackingTerms& t) {
  return fmt::format("  {:<10} RMSE x,y,z [{}, {}, {}] m, φ,θ,ψ [{}, {}, {}] deg; saturation {}; chattering {} N/s\n",
                     label, G(t.rmse[0]), G(t.rmse[1]), G(t.rmse[2]), G(t.rmse[3] * 180.0 / 3.141592653589793),
                     G(t.rmse[4] * 180.0 / 3.141592653589793), G(t.rmse[5] * 180.0 / 3.141592653589793),
                     G(t.saturation_fraction), G(t.total_variation));
}

}  // namespace

int RunTuneCommand(const TuneArgs& args, std::ostream& out, std::ostream& err) {
  tune::TuneOptions o;
  if (args.objective == "bound") {
    o.objective = tune::Objective::kBound;
  } else if (args.objective == "tracking") {
    o.objective = tune::Objective::kTracking;
  } else {
    throw InputError("--objective", args.objective, "one of bound, tracking");
  }
  {
    const std::filesystem::path path(args.scenario);
    o.scenario = path.extension() == ".yaml" || path.extension() == ".yml"
                     ? io::LoadScenarioYaml(path)
                     : scenario::FindBuiltinScenario(args.scenario);
  }
  if (!args.margin.empty()) {
    o.margins = tune::Margins::All(ParseDouble("--margin", args.margin, 1e-12, 0.5, "a margin in [1e-12, 0.5]"));
  }
  if (!args.max_iter.empty()) {
    o.max_iter = static_cast<int>(ParseUnsigned("--max-iter", args.max_iter, 0, 10000, "an integer in [0, 10000]"));
  }
  if (!args.threads.empty()) {
    o.threads = static_cast<int>(ParseUnsigned("--threads", args.threads, 1, 64, "an integer in [1, 64]"));
  }
  if (!args.ipopt_print_level.empty()) {
    o.ipopt_print_level = static_cast<int>(
        ParseUnsigned("--ipopt-print-level", args.ipopt_print_level, 0, 12, "an integer in [0, 12]"));
  }
  if (!args.thrust_fraction.empty()) {
    o.thrust_fraction = ParseDouble("--thrust-fraction", args.thrust_fraction, 1e-6, 1.0, "a fraction in [1e-6, 1]");
  }
  o.free_m = args.free_m;
  const std::filesystem::path out_path(args.out.empty() ? std::string("tuned_gains.yaml") : args.out);
  {
    const std::filesystem::path dir = out_path.has_parent_path() ? out_path.parent_path() : ".";
    std::error_code ec;
    if (out_path.filename().empty() || !std::filesystem::is_directory(dir, ec) ||
        std::filesystem::is_directory(out_path, ec)) {
      throw InputError("--out", out_path.string(), "a file name in an existing directory");
    }
  }
  o.Validate();

  out << fmt::format("uuvsmc tune: objective {}, scenario {}, margin {}, m {}\n", tune::ToString(o.objective),
                     o.scenario.name, G(o.margins.eigen), o.free_m ? "free" : "fixed at " + G(o.start.m));
  const tune::ProgressCallback progress = [&](const tune::IterationInfo& i) {
    if (args.quiet) return;
    out << fmt::format("  {:<10} iter {:>3}  objective {:>14.8g}  constraint violation {:>9.3g}  evaluations {}\n",
                       i.projection ? "projection" : "solve", i.iteration, i.objective, i.constraint_violation,
                       i.evaluations);
    out.flush();
  };
  const tune::TuneResult r = tune::Tune(o, progress);

  out << fmt::format("Ipopt: {} after {} iterations (+ {} projection iterations); {} objective evaluations{}; "
                     "wall {:.1f} s\n",
                     r.ipopt_status_text, r.iterations, r.projection_iterations, r.evaluations,
                     o.objective == tune::Objective::kTracking ? " (simulations)" : "", r.wall_time_s);
  out << fmt::format("objective: start (projected) {}, final {}{}\n", G(r.objective_start), G(r.objective_final),
                     r.returned_best_feasible ? " (the best feasible evaluated point, not Ipopt's last iterate)" : "");
  if (r.tracking_reference) out << TermsLine("paper", *r.tracking_reference);
  if (r.tracking_start) out << TermsLine("start", *r.tracking_start);
  if (r.tracking_final) out << TermsLine("tuned", *r.tracking_final);
  out << "start (the paper's gains projected into the feasible set):\n" << GainsText(r.start);
  out << "tuned gains:\n" << GainsText(r.gains);
  const int worst = r.constraints.argmin;
  out << fmt::format("smallest constraint slack (margin subtracted): {} ({}[{}])\n", G(r.constraints.min_value),
                     tune::kConstraintCheckIds[worst % tune::kConstraintsPerDof],
                     kDofNames[worst / tune::kConstraintsPerDof]);

  if (!r.verified) {
    err << "uuvsmc tune: the returned point fails verify (controller scope); nothing written:";
    for (const verify::Check& c : r.verification.checks) {
      if (!c.required) continue;
      if (c.holds && c.certificate != verify::Certificate::kDisagree &&
          c.certificate != verify::Certificate::kUndecided) {
        continue;
      }
      err << fmt::format(" {}{} margin {} ({})", c.id, c.dof ? std::string("[") + kDofNames[*c.dof] + "]" : "",
                         G(c.margin), verify::ToString(c.certificate));
    }
    err << "\n";
    return 1;
  }
  io::WriteFileAtomically(out_path, ControllerOnlyYaml(r.gains));
  int required = 0;
  for (const verify::Check& c : r.verification.checks) required += c.required ? 1 : 0;
  out << fmt::format("verify (controller scope, interval certificate): all {} required checks hold; wrote {}\n",
                     required, out_path.string());
  return 0;
}

}  // namespace uuvsmc::cli
