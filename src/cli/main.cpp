// The uuvsmc command-line tool. Exit codes (docs/architecture.md "Exit codes", core/errors.hpp ExitCode): 0 success;
// 1 a check failed (verify, tune) or a run failed numerically; 2 bad input, with one line on stderr naming the
// field, the value and what is allowed; 3 reserved (inconclusive); 4 an output could not be created or written,
// naming the path and the system's reason; 5 an internal error (a bug), asking for a report.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <string>

#include "cli/app.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "uuvsmc/core/errors.hpp"
#include "uuvsmc/core/status.hpp"
#include "uuvsmc/io/read_file.hpp"
#include "uuvsmc/registry/registry.hpp"

namespace {

constexpr int kExitBadInput = static_cast<int>(uuvsmc::ExitCode::kBadInput);

/// "cvode (default) | arkode | rk4": the integrator registry, the default marked.
std::string IntegratorChoices() {
  const uuvsmc::sim::IntegratorKind default_kind = uuvsmc::sim::SimOptions{}.integrator;
  std::string out;
  for (const uuvsmc::registry::IntegratorEntry& e : uuvsmc::registry::Integrators()) {
    out += (out.empty() ? "" : " | ") + std::string(e.name) + (e.kind == default_kind ? " (default)" : "");
  }
  return out;
}

/// The subcommand named by argv[1], or nullptr.
const CLI::App* FindSubcommand(const CLI::App& app, int argc, char** argv) {
  if (argc < 2) return nullptr;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == argv[1]) return sub;
  }
  return nullptr;
}

/// An option that takes a value, given as its last argument or followed by another option (`--gains --out x`), is
/// named itself: CLI11 would take the next option as the value or blame a later argument.
void RequireOptionValues(const CLI::App& sub, int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--", 0) != 0 || arg.find('=') != std::string::npos) continue;
    const CLI::Option* opt = nullptr;
    for (const CLI::Option* o : sub.get_options()) {
      if (o->check_lname(arg.substr(2))) opt = o;
    }
    if (opt == nullptr || opt->get_items_expected_min() == 0) continue;  // unknown (CLI11 names it) or a flag
    if (i + 1 == argc) throw uuvsmc::InputError(arg, "(missing)", "a value after " + arg + "; nothing follows it");
    const std::string next = argv[i + 1];
    if (next.size() > 2 && next.rfind("--", 0) == 0) {
      throw uuvsmc::InputError(arg, "(missing)", "a value after " + arg + "; it is followed by the option " +
                                                     uuvsmc::io::EscapeBytes(next));
    }
    ++i;  // the value
  }
}

/// Every option given (and the positional SCENARIO) has a non-empty value in UTF-8: an empty value never means
/// "the default" (leave the option out for that), and text that is not UTF-8 never reaches a report.
void RequireGivenValues(const CLI::App& sub) {
  for (const CLI::Option* opt : sub.get_options()) {
    if (opt->count() == 0 || opt->get_items_expected_min() == 0) continue;  // not given, or a flag
    for (const std::string& value : opt->results()) {
      if (value.empty()) {
        throw uuvsmc::InputError(opt->get_name(), "(empty)",
                                 opt->nonpositional() ? "a value; leave the option out for its default"
                                                      : "a built-in scenario name or a YAML file");
      }
      uuvsmc::io::RequireUtf8(opt->get_name(), value);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  using uuvsmc::cli::SimulateArgs;
  using uuvsmc::registry::Names;
  CLI::App app{"uuvsmc: ESHSMO + FSTSMC trajectory tracking for a 6-DOF UUV, with verification of the paper's "
               "claims"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("uuvsmc ") + uuvsmc::cli::VersionString());

  SimulateArgs sim;
  CLI::App* simulate = app.add_subcommand("simulate", "Run one closed-loop scenario");
  simulate->add_option("SCENARIO", sim.scenario, "built-in scenario name (see `uuvsmc scenarios`) or YAML file")
      ->required();
  simulate->add_option("--controller", sim.controller,
                       Names(uuvsmc::registry::Controllers(), " | ") + " (default: the scenario's)");
  simulate->add_option("--observer", sim.observer,
                       Names(uuvsmc::registry::Observers(), " | ") + " (default: the scenario's)");
  simulate->add_option("--gains", sim.gains, "gains YAML file (default: the paper's gains)");
  simulate->add_option("--integrator", sim.integrator, IntegratorChoices());
  simulate->add_option("--rtol", sim.rtol, "CVODE/ARKODE relative tolerance (default 1e-8)");
  simulate->add_option("--atol", sim.atol, "CVODE/ARKODE absolute tolerance (default 1e-10)");
  simulate->add_option("--dt", sim.dt, "control period in s (default: the scenario's)");
  simulate->add_option("--t-end", sim.t_end, "horizon in s (default: the scenario's)");
  simulate->add_option("--seed", sim.seed, "measurement-noise seed (default 1)");
  simulate->add_option("--observer-substeps", sim.observer_substeps,
                       "observer steps per control period (default: the scenario's)");
  simulate->add_option("--csv-every", sim.csv_every, "write every Nth control sample to trajectory.csv (default 10)");
  simulate->add_option("--out", sim.out, "output directory for trajectory.csv and metrics.json");

  CLI::App* scenarios = app.add_subcommand("scenarios", "List the built-in scenarios");

  std::string reproduce_out;
  bool reproduce_quick = false;
  CLI::App* reproduce =
      app.add_subcommand("reproduce", "Run the paper's scenarios and print Tables 2 and 3, paper beside ours");
  reproduce->add_option("--out", reproduce_out, "output directory (default out/reproduce)");
  reproduce->add_flag("--quick", reproduce_quick, "shorter horizons (smoke run; not comparable to the paper)");

  std::string verify_gains;
  bool verify_json = false;
  CLI::App* verify = app.add_subcommand("verify", "Check every stability condition of the paper for given gains");
  verify->add_option("--gains", verify_gains, "gains YAML file (default: the paper's gains)");
  verify->add_flag("--json", verify_json, "machine-readable output");

  uuvsmc::cli::TuneArgs tune_args;
  CLI::App* tune = app.add_subcommand("tune", "Synthesise FSTSMC gains that satisfy Theorem 2's conditions (Ipopt)");
  tune->add_option("--objective", tune_args.objective, "bound | tracking (default tracking)");
  tune->add_option("--scenario", tune_args.scenario, "built-in scenario name or YAML file (default paper-s1)");
  tune->add_option("--margin", tune_args.margin, "margin of every constraint (default 1e-3)");
  tune->add_option("--out", tune_args.out, "gains YAML to write (default tuned_gains.yaml)");
  tune->add_option("--max-iter", tune_args.max_iter,
                   "Ipopt iterations of the main solve (default 40 tracking, 500 bound)");
  tune->add_option("--threads", tune_args.threads, "threads for the finite differences (default 2)");
  tune->add_option("--thrust-fraction", tune_args.thrust_fraction,
                   "tracking: largest (smooth) fraction of samples with a saturated thruster (default: the paper "
                   "gains')");
  tune->add_flag("--free-m", tune_args.free_m, "let m vary (m >= 2 + margin); default m fixed at 3");
  tune->add_flag("--quiet", tune_args.quiet, "no per-iteration progress");
  tune->add_option("--ipopt-print-level", tune_args.ipopt_print_level, "Ipopt's own log level (default 0: none)");

  // An unknown command word is named explicitly (CLI11 would only say that a subcommand is required).
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->get_name() == word;
    if (!known) {
      std::cerr << "uuvsmc: COMMAND = " << word << ": one of simulate, scenarios, reproduce, verify, tune\n";
      return kExitBadInput;
    }
  }

  try {
    if (const CLI::App* sub = FindSubcommand(app, argc, argv)) RequireOptionValues(*sub, argc, argv);
  } catch (...) {
    return uuvsmc::cli::ExitCodeFor(std::current_exception(), std::cerr);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << "uuvsmc " << uuvsmc::cli::VersionString() << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "uuvsmc: " << uuvsmc::cli::OneLine(e.what()) << " (see uuvsmc --help)\n";
    return kExitBadInput;
  }

  try {
    for (const CLI::App* sub : app.get_subcommands()) RequireGivenValues(*sub);
    if (*simulate) return uuvsmc::cli::RunSimulateCommand(sim, std::cout, std::cerr);
    if (*scenarios) return uuvsmc::cli::RunScenariosCommand(std::cout);
    if (*reproduce) return uuvsmc::cli::RunReproduceCommand(reproduce_out, reproduce_quick, std::cout, std::cerr);
    if (*verify) return uuvsmc::cli::RunVerifyCommand(verify_gains, verify_json, std::cout, std::cerr);
    if (*tune) return uuvsmc::cli::RunTuneCommand(tune_args, std::cout, std::cerr);
  } catch (...) {
    return uuvsmc::cli::ExitCodeFor(std::current_exception(), std::cerr);
  }
  return kExitBadInput;
}
