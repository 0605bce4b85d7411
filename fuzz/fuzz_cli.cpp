// libFuzzer target: the command line of the uuvsmc executable (cli/command_line.hpp), on an argv made of the input
// split at NUL bytes (a real argv cannot hold NUL either). Each input is parsed by a fresh CLI11 app and validated
// as the subcommand would validate it, up to the point where work would start: `simulate` builds its experiment
// (scenario, gains file, every option: cli::BuildExperiment) and parses --csv-every; `verify` loads its gains file;
// `tune`, `reproduce` and `scenarios` are parsed only (their validation is inside the Run*Command functions, next to
// the work). Oracle (oracle.hpp): the parse answers with exit code 0 (help, version) or 2 with exactly one line on
// stderr, or hands over to a command whose validation passes or ends in exit code 2 with one line on stderr
// (cli::ExitCodeFor, as the executable answers).
//
// Files: the target works in a fresh scratch directory holding gains.yaml and scenario.yaml (valid files, so that
// argv can name them), and skips arguments containing '/' so that nothing outside it is read.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/app.hpp"
#include "cli/command_line.hpp"
#include "cli/exit_codes.hpp"
#include "cli/parse.hpp"
#include "oracle.hpp"
#include "uuvsmc/app/experiment.hpp"
#include "uuvsmc/io/gains_yaml.hpp"

namespace uuvsmc::cli {
// Defined in src/cli/cmd_simulate.cpp: the validated experiment of `uuvsmc simulate`, before anything runs.
app::Experiment BuildExperiment(const SimulateArgs& args);
}  // namespace uuvsmc::cli

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("uuvsmc_fuzz_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::filesystem::current_path(dir);
  std::ofstream("gains.yaml") << "controller:\n  type: fstsmc\n  m: 3\n  K2: [1, 1, 1, 1, 1, 1]\n"
                                 "observer:\n  type: eshsmo\n  l1: 20\n";
  std::ofstream("scenario.yaml") << "base: paper-s1\nname: fuzz\nt_end: 1\ndt: 0.01\n";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using uuvsmc::fuzz::Finding;
  std::vector<std::string> args{"uuvsmc"};
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\0') {
      args.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (size > 0) args.push_back(current);
  std::vector<const char*> argv;
  for (const std::string& a : args) {
    if (a.find('/') != std::string::npos) return -1;  // stay inside the scratch directory; not kept in the corpus
    argv.push_back(a.c_str());
  }

  uuvsmc::cli::CommandLine command_line;
  std::ostringstream out;
  std::ostringstream err;
  std::optional<int> answered;
  try {
    answered = command_line.Parse(static_cast<int>(argv.size()), argv.data(), out, err);
  } catch (const std::exception& e) {
    Finding(std::string("cli: an exception escaped the parse: ") + e.what());
  } catch (...) {
    Finding("cli: an exception of unknown type escaped the parse");
  }
  if (answered) {
    if (*answered != 0 && *answered != 2) Finding("cli: the parse answered exit code " + std::to_string(*answered));
    const std::string e = err.str();
    if (*answered == 2 && (e.empty() || e.find('\n') != e.size() - 1 || e.rfind("uuvsmc: ", 0) != 0)) {
      Finding("cli: exit code 2 without exactly one 'uuvsmc: ' line on stderr: '" + e + "'");
    }
    if (*answered == 0 && !e.empty()) Finding("cli: exit code 0 with text on stderr: '" + e + "'");
    return 0;
  }
  // The validation: what escapes it becomes the exit code and the stderr line as in CommandLine::Run.
  try {
    if (command_line.simulate()) {
      const uuvsmc::cli::SimulateArgs& a = command_line.simulate_args();
      (void)uuvsmc::cli::BuildExperiment(a);
      if (!a.csv_every.empty()) {
        (void)uuvsmc::cli::ParseUnsigned("--csv-every", a.csv_every, 1, 1000000, "an integer >= 1");
      }
    } else if (command_line.verify() && !command_line.verify_gains().empty()) {
      (void)uuvsmc::io::LoadGainsYaml(command_line.verify_gains());
    }
  } catch (...) {
    std::ostringstream line;
    const int code = uuvsmc::cli::ExitCodeFor(std::current_exception(), line);
    const std::string e = line.str();
    if (code != 2 || e.find('\n') != e.size() - 1 || e.find('\0') != std::string::npos) {
      Finding("cli: the validation answered exit code " + std::to_string(code) + " with '" + e + "'");
    }
  }
  return 0;
}
