/// @file
/// Helpers shared by the benchmark programs: a failure registry (a fixture whose self-check fails records it
/// here and the program exits non-zero, so the ctest dry run catches it) and the custom main.
#pragma once

#include <string>

namespace uuvsmc::bench {

/// Records a failed self-check (printed to stderr at once); main() then returns 1.
void ReportFailure(const std::string& what);
[[nodiscard]] bool AnyFailure() noexcept;

/// True in a dry run (--uuvsmc_dry_run).
[[nodiscard]] bool DryRun() noexcept;

/// The custom main of every benchmark executable: the build guard, --uuvsmc_dry_run, context (build type,
/// compiler, flags, git) in the report, and a non-zero exit on a failed self-check.
int Main(int argc, char** argv);

}  // namespace uuvsmc::bench
