// The uuvsmc command-line tool. Exit codes (docs/architecture.md "Exit codes", core/errors.hpp ExitCode): 0 success;
// 1 a check failed (verify, tune) or a run failed numerically; 2 bad input, with one line on stderr naming the
// field, the value and what is allowed; 3 reserved (inconclusive); 4 an output could not be created or written,
// naming the path and the system's reason; 5 an internal error (a bug), asking for a report. The options are those
// of cli/command_line.hpp.
// Under mpirun (a build with MPI) MPI is initialised for the whole run and finalised at its end
// (campaign::MpiSession); a plain run never touches MPI.
#include <exception>
#include <iostream>
#include <optional>

#include "cli/command_line.hpp"
#include "uuvsmc/campaign/executor.hpp"
#include "uuvsmc/core/errors.hpp"

int main(int argc, char** argv) {
  std::optional<uuvsmc::campaign::MpiSession> mpi;
  try {
    mpi.emplace();
  } catch (const std::exception& e) {
    std::cerr << "uuvsmc: internal error: cannot start MPI: " << e.what() << "\n";
    return static_cast<int>(uuvsmc::ExitCode::kInternalError);
  }
  uuvsmc::cli::CommandLine command_line;
  if (const std::optional<int> answered = command_line.Parse(argc, argv, std::cout, std::cerr)) return *answered;
  return command_line.Run(std::cout, std::cerr);
}
