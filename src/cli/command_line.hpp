// The command line of the uuvsmc executable: the CLI11 app with every subcommand and option, parsed on an argv
// without running anything (main.cpp runs the command; fuzz/fuzz_cli.cpp drives the parse and the validation).
#pragma once

#include <CLI/CLI.hpp>
#include <exception>
#include <optional>
#include <ostream>
#include <string>

#include "cli/app.hpp"
#include "cli/cmd_campaign.hpp"
#include "cli/cmd_show.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/read_file.hpp"
#include "uuvsmc/registry/registry.hpp"
#include "uuvsmc/sim/run_types.hpp"

namespace uuvsmc::cli {

/// "cvode (default) | arkode | rk4": the integrator registry, the default marked.
inline std::string IntegratorChoices() {
  const sim::IntegratorKind default_kind = sim::SimOptions{}.integrator;
  std::string out;
  for (const registry::IntegratorEntry& e : registry::Integrators()) {
    out += (out.empty() ? "" : " | ") + std::string(e.name) + (e.kind == default_kind ? " (default)" : "");
  }
  return out;
}

/// "paper | bluerov2-heavy": the vehicle registry.
inline std::string VehicleChoices() { return registry::Names(registry::Vehicles(), " | "); }

/// The subcommand named by argv[1], or nullptr.
inline const CLI::App* FindSubcommand(const CLI::App& app, int argc, const char* const* argv) {
  if (argc < 2) return nullptr;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == argv[1]) return sub;
  }
  return nullptr;
}

/// An option that takes a value, given as its last argument or followed by another option (`--gains --out x`), is
/// named itself: CLI11 would take the next option as the value or blame a later argument.
inline void RequireOptionValues(const CLI::App& sub, int argc, const char* const* argv) {
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg.find('=') != std::string::npos) continue;
    const CLI::Option* opt = nullptr;
    for (const CLI::Option* o : sub.get_options()) {
      if (o->check_lname(arg.substr(2))) opt = o;
    }
    if (opt == nullptr || opt->get_items_expected_min() == 0) continue;  // unknown (CLI11 names it) or a flag
    if (i + 1 == argc) throw InputError(arg, "(missing)", "a value after " + arg + "; nothing follows it");
    const std::string next = argv[i + 1];
    if (next.size() > 2 && next.rfind("--", 0) == 0) {
      throw InputError(arg, "(missing)",
                       "a value after " + arg + "; it is followed by the option " + io::EscapeBytes(next));
    }
    ++i;  // the value
  }
}

/// Every option given (and the positional SCENARIO) has a non-empty value in UTF-8: an empty value never means
/// "the default" (leave the option out for that), and text that is not UTF-8 never reaches a report.
inline void RequireGivenValues(const CLI::App& sub) {
  for (const CLI::Option* opt : sub.get_options()) {
    if (opt->count() == 0 || opt->get_items_expected_min() == 0) continue;  // not given, or a flag
    for (const std::string& value : opt->results()) {
      if (value.empty()) {
        throw InputError(opt->get_name(), "(empty)",
                         opt->nonpositional()                ? "a value; leave the option out for its default"
                         : opt->get_name() == "SCENARIO" ? "a built-in scenario name or a YAML file"
                                                         : "a value");
      }
      io::RequireUtf8(opt->get_name(), value);
    }
  }
}

/// Every subcommand's options, bound to the raw text they hold after Parse().
class CommandLine {
 public:
  CommandLine() {
    using registry::Names;
    app_.require_subcommand(1);
    app_.set_version_flag("--version", std::string("uuvsmc ") + VersionString());

    simulate_ = app_.add_subcommand("simulate", "Run one closed-loop scenario");
    simulate_->add_option("SCENARIO", sim_.scenario, "built-in scenario name (see `uuvsmc scenarios`) or YAML file")
        ->required();
    simulate_->add_option("--controller", sim_.controller,
                          Names(registry::Controllers(), " | ") + " (default: the scenario's)");
    simulate_->add_option("--observer", sim_.observer,
                          Names(registry::Observers(), " | ") + " (default: the scenario's)");
    simulate_->add_option("--gains", sim_.gains, "gains YAML file (default: the paper's gains)");
    simulate_->add_option("--integrator", sim_.integrator, IntegratorChoices());
    simulate_->add_option("--attitude", sim_.attitude,
                          "euler (default) | quaternion: the plant's attitude coordinates (quaternion: regular at "
                          "theta = +-90 deg)");
    simulate_->add_option("--rtol", sim_.rtol, "CVODE/ARKODE relative tolerance (default 1e-8)");
    simulate_->add_option("--atol", sim_.atol, "CVODE/ARKODE absolute tolerance (default 1e-10)");
    simulate_->add_option("--dt", sim_.dt, "control period in s (default: the scenario's)");
    simulate_->add_option("--t-end", sim_.t_end, "horizon in s (default: the scenario's)");
    simulate_->add_option("--seed", sim_.seed, "measurement-noise seed (default 1)");
    simulate_->add_option("--observer-substeps", sim_.observer_substeps,
                          "observer steps per control period (default: the scenario's)");
    simulate_->add_option("--csv-every", sim_.csv_every,
                          "write every Nth control sample to trajectory.csv (default 10)");
    simulate_->add_option("--out", sim_.out, "output directory for trajectory.csv and metrics.json");
    simulate_->add_flag("--log-sliding", sim_.log_sliding,
                        "add the controller's sliding variable s_1..s_6 to trajectory.csv (NaN for pid)");
    simulate_->add_option("--vehicle", sim_.vehicle,
                          VehicleChoices() + " or a vehicle YAML file (default: the scenario's, else paper)");
    simulate_->add_option("--plant-vehicle", sim_.plant_vehicle,
                          "the plant's vehicle when it differs from --vehicle (model mismatch): a name or a file");

    scenarios_ = app_.add_subcommand("scenarios", "List the built-in scenarios");
    vehicles_ = app_.add_subcommand("vehicles", "List the built-in vehicles");
    show_ = app_.add_subcommand(
        "show", "Print a complete, loadable YAML file: show scenario NAME | show gains | show vehicle NAME");
    show_->add_option("KIND", show_args_.kind, "scenario | gains | vehicle")->required();
    show_->add_option("NAME", show_args_.name,
                      "show scenario: a built-in scenario name (see `uuvsmc scenarios`); show vehicle: " +
                          VehicleChoices() + " or a vehicle YAML file");
    show_->add_option("--controller", show_args_.controller,
                      "show gains: " + Names(registry::Controllers(), " | ") + " (default fstsmc)");
    show_->add_option("--observer", show_args_.observer,
                      "show gains: " + Names(registry::Observers(), " | ") + " (default eshsmo)");

    reproduce_ =
        app_.add_subcommand("reproduce", "Run the paper's scenarios and print Tables 2 and 3, paper beside ours");
    reproduce_->add_option("--out", reproduce_out_, "output directory (default out/reproduce)");
    reproduce_->add_flag("--quick", reproduce_quick_, "shorter horizons (smoke run; not comparable to the paper)");
    reproduce_->add_flag("--no-report", reproduce_no_report_, "do not write DIR/report.html");

    report_ = app_.add_subcommand("report", "Write one self-contained HTML report of an output (docs/report.md)");
    report_->add_option("PATH", report_args_.path,
                        "a simulate, reproduce or campaign --out folder, or a verify --json file")
        ->required();
    report_->add_option("--out", report_args_.out, "the HTML file (default PATH/report.html, or PATH.html for a file)");
    report_->add_option("--figures", report_args_.figures,
                        "also write every figure as DIR/ID.svg and DIR/ID.png (needs headless chromium)");

    verify_ = app_.add_subcommand("verify",
                                  "Certify the stability theorems for given gains (or audit the paper's proof)");
    verify_->add_option("--mode", verify_args_.mode,
                        "certify (default): proven/refuted/inconclusive per theorem | audit: the paper's proof as "
                        "printed, claim by claim");
    verify_->add_option("--gains", verify_args_.gains, "gains YAML file (default: the paper's gains)");
    verify_->add_flag("--json", verify_args_.json, "machine-readable output");
    verify_->add_option("--vehicle", verify_args_.vehicle,
                        VehicleChoices() + " or a vehicle YAML file (default paper)");
    verify_->add_option("--scenario", verify_args_.scenario,
                        "scenario (built-in name or YAML file) whose disturbance and current give the derived "
                        "assumptions (default paper-s2)");
    verify_->add_option("--assume", verify_args_.assume,
                        "certify: YAML file of assumptions (docs/certify.md), over the gains and scenario files' "
                        "assumptions: sections and the derived defaults");
    verify_->add_option("--certificate", verify_args_.certificate,
                        "certify: write every proven condition's certificate to this JSON file "
                        "(uuvsmc-check-certificate re-checks it)");

    tune_ = app_.add_subcommand("tune", "Synthesise FSTSMC gains that satisfy Theorem 2's conditions (Ipopt)");
    tune_->add_option("--objective", tune_args_.objective, "bound | tracking (default tracking)");
    tune_->add_option("--constraints", tune_args_.constraints,
                      "certify | audit: Theorem 2 of certify mode, or the paper's split (default certify)");
    tune_->add_option("--scenario", tune_args_.scenario,
                      "built-in scenario name or YAML file (default paper-s1; paper-s2 with --tune observer|both)");
    tune_->add_option("--margin", tune_args_.margin, "margin of every constraint (default 1e-3)");
    tune_->add_option("--out", tune_args_.out, "gains YAML to write (default tuned_gains.yaml)");
    tune_->add_option("--max-iter", tune_args_.max_iter,
                      "Ipopt iterations of the main solve (default 40 tracking, 500 bound)");
    tune_->add_option("--threads", tune_args_.threads, "threads for the finite differences (default 2)");
    tune_->add_option("--gradient", tune_args_.gradient,
                      "tracking gradient: exact (forward-mode AD; no observer, no noise) | central | forward "
                      "(default forward)");
    tune_->add_option("--hessian", tune_args_.hessian,
                      "tracking: Ipopt's Hessian, differences (of the exact gradient, one Dual run per free "
                      "variable) | gauss-newton (from the exact gradient's Dual run) | lbfgs (default lbfgs); "
                      "differences and gauss-newton need --gradient exact");
    tune_->add_option("--smoothing", tune_args_.smoothing,
                      "tracking: relative boundary layer of the signed powers in the smooth surrogate Ipopt "
                      "optimises (default 1e-2 with --gradient exact, no observer; --smoothing 0 alone: the exact "
                      "loop); the gains are re-checked on the exact loop");
    tune_->add_option("--smooth-clip", tune_args_.smooth_clip, "tracking surrogate: smooth thrust clip width, N "
                      "(default 20; 0: the exact clip)");
    tune_->add_option("--smooth-tv", tune_args_.smooth_tv, "tracking surrogate: smooth |du| width in the total "
                      "variation, N (default 5)");
    tune_->add_option("--smooth-excess", tune_args_.smooth_excess, "tracking surrogate: log-sum-exp width of the "
                      "saturation excess, N (default 10)");
    tune_->add_option("--thrust-fraction", tune_args_.thrust_fraction,
                      "tracking: largest (smooth) fraction of samples with a saturated thruster (default: the paper "
                      "gains')");
    tune_->add_option("--vehicle", tune_args_.vehicle,
                      VehicleChoices() + " or a vehicle YAML file (default: the scenario's, else paper)");
    tune_->add_flag("--free-m", tune_args_.free_m, "let m vary (m >= 2 + margin); default m fixed at 3");
    tune_->add_option("--fix", tune_args_.fix,
                      "gain kinds held at the start (the paper's gains), comma-separated from C, K1, K2, K3, K4 "
                      "(default none: all free)");
    tune_->add_flag("--quiet", tune_args_.quiet, "no per-iteration progress");
    tune_->add_option("--ipopt-print-level", tune_args_.ipopt_print_level,
                      "Ipopt's own log level (default 0: none)");
    // Honest outcomes (docs/tuning.md "Outcomes").
    tune_->add_option("--max-time", tune_args_.max_time,
                      "wall-clock limit in seconds; the run then stops with the best feasible point (default none)");
    tune_->add_flag("--write-best", tune_args_.write_best,
                    "write the best point even when the run is not accepted (exit 1); the file's header says so");
    tune_->add_flag("--history", tune_args_.history,
                    "also write OUT.history.json (every Ipopt iteration, the outcome and its checks, the gains; "
                    "for every outcome): `uuvsmc report` draws it");
    // Observer gains (docs/tuning.md "Observer gains").
    tune_->add_option("--tune", tune_args_.target,
                      "controller | observer | both: the FSTSMC gains, the ESHSMO's beta1..beta3 under Theorem 1, "
                      "or both (default controller)");
    tune_->add_option("--robust", tune_args_.robust,
                      "campaign YAML: minimise a risk of the tracking cost over its sampled experiments");
    tune_->add_option("--robust-samples", tune_args_.robust_samples,
                      "robust: training samples 0..N-1 of the campaign (default 8)");
    tune_->add_option("--robust-holdout", tune_args_.robust_holdout,
                      "robust: held-out samples N..N+M-1 evaluated after the solve (default 0)");
    tune_->add_option("--risk", tune_args_.risk, "robust: mean | worst | cvar:ALPHA (default worst)");
    tune_->add_option("--method", tune_args_.method, "ipopt | pso (pagmo's particle swarm; default ipopt)");
    tune_->add_option("--evaluations", tune_args_.evaluations, "pso: objective evaluations (default 2000)");
    tune_->add_option("--seed", tune_args_.seed, "pso: the swarm's seed (default 1)");

    campaign_ = app_.add_subcommand("campaign",
                                    "Run a Monte Carlo campaign or sweep (docs/campaigns.md): campaign FILE | "
                                    "campaign merge DIR... --out DIR");
    campaign_->add_option("ARGS", campaign_args_.positional, "a campaign YAML file, or merge DIR... (shard directories)")
        ->required();
    campaign_->add_option("--out", campaign_args_.out, "campaign directory (default out/campaign-NAME)");
    campaign_->add_option("--threads", campaign_args_.threads, "worker threads (default 1)");
    campaign_->add_option("--shard", campaign_args_.shard, "I/N: run only the samples with index = I (mod N)");
    campaign_->add_flag("--resume", campaign_args_.resume, "continue the store in --out (the same campaign file)");
  }
  CommandLine(const CommandLine&) = delete;
  CommandLine& operator=(const CommandLine&) = delete;

  /// Parses argv (argv[0] is the program name). @returns the exit code when the command line is answered without
  /// running a command (help and version: 0 with the text on `out`; an unknown command word, an option missing its
  /// value, an empty or non-UTF-8 value or a CLI11 parse error: exit code 2 with one line on `err`), std::nullopt
  /// when a subcommand is to run (Run()).
  std::optional<int> Parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
    // An unknown command word is named explicitly (CLI11 would only say that a subcommand is required).
    if (argc > 1 && argv[1][0] != '-') {
      const std::string word = argv[1];
      bool known = false;
      for (const CLI::App* sub : app_.get_subcommands({})) known = known || sub->get_name() == word;
      if (!known) {
        err << "uuvsmc: " << OneLine("COMMAND = " + word + ": one of simulate, scenarios, vehicles, show, reproduce, verify, tune, campaign, report")
            << "\n";
        return kExitBadInput;
      }
    }
    try {
      if (const CLI::App* sub = FindSubcommand(app_, argc, argv)) RequireOptionValues(*sub, argc, argv);
    } catch (...) {
      return ExitCodeFor(std::current_exception(), err);
    }
    try {
      app_.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      out << app_.help();
      return 0;
    } catch (const CLI::CallForAllHelp&) {
      out << app_.help("", CLI::AppFormatMode::All);
      return 0;
    } catch (const CLI::CallForVersion&) {
      out << "uuvsmc " << VersionString() << "\n";
      return 0;
    } catch (const CLI::ParseError& e) {
      err << "uuvsmc: " << OneLine(e.what()) << " (see uuvsmc --help)\n";
      return kExitBadInput;
    }
    try {
      for (const CLI::App* sub : app_.get_subcommands()) RequireGivenValues(*sub);
    } catch (...) {
      return ExitCodeFor(std::current_exception(), err);
    }
    return std::nullopt;
  }

  /// Runs the parsed subcommand; what escapes it becomes its exit code and one line on `err` (ExitCodeFor).
  int Run(std::ostream& out, std::ostream& err) {
    try {
      if (*simulate_) return RunSimulateCommand(sim_, out, err);
      if (*scenarios_) return RunScenariosCommand(out);
      if (*vehicles_) return RunVehiclesCommand(out);
      if (*show_) return RunShowCommand(show_args_, out);
      if (*reproduce_) return RunReproduceCommand(reproduce_out_, reproduce_quick_, reproduce_no_report_, out, err);
      if (*report_) return RunReportCommand(report_args_, out, err);
      if (*verify_) return RunVerifyCommand(verify_args_, out, err);
      if (*tune_) return RunTuneCommand(tune_args_, out, err);
      if (*campaign_) return RunCampaignCommand(campaign_args_, out, err);
    } catch (...) {
      return ExitCodeFor(std::current_exception(), err);
    }
    return kExitBadInput;
  }

  [[nodiscard]] bool simulate() const { return simulate_->parsed(); }
  [[nodiscard]] bool verify() const { return verify_->parsed(); }
  [[nodiscard]] bool tune() const { return tune_->parsed(); }
  [[nodiscard]] const SimulateArgs& simulate_args() const { return sim_; }
  [[nodiscard]] const std::string& verify_gains() const { return verify_args_.gains; }
  [[nodiscard]] const TuneArgs& tune_args() const { return tune_args_; }

 private:
  static constexpr int kExitBadInput = static_cast<int>(ExitCode::kBadInput);

  CLI::App app_{"uuvsmc: ESHSMO + FSTSMC trajectory tracking for a 6-DOF UUV, with verification of the paper's "
                "claims"};
  CLI::App* simulate_{nullptr};
  CLI::App* scenarios_{nullptr};
  CLI::App* vehicles_{nullptr};
  CLI::App* show_{nullptr};
  CLI::App* reproduce_{nullptr};
  CLI::App* verify_{nullptr};
  CLI::App* tune_{nullptr};
  SimulateArgs sim_;
  std::string reproduce_out_;
  bool reproduce_quick_{false};
  bool reproduce_no_report_{false};
  CLI::App* report_{nullptr};
  ReportArgs report_args_;
  VerifyArgs verify_args_;
  TuneArgs tune_args_;
  ShowArgs show_args_;
  CLI::App* campaign_{nullptr};
  CampaignArgs campaign_args_;
};

}  // namespace uuvsmc::cli
