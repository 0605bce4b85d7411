// The build guard alone, compiled by benchmarks/CMakeLists.txt with -O0 -UNDEBUG: it must refuse (print the
// guard's message, exit kGuardExitCode). benchmarks/dry_run.cmake checks that it does, so a guard that no longer
// detects an unoptimised build fails ctest.
#include <cstdio>

#include "support/build_guard.hpp"

int main() {
  if (!uuvsmc::bench::kOptimisedBuild) {
    std::fprintf(stderr, "%s\n", uuvsmc::bench::kGuardMessage);
    return uuvsmc::bench::kGuardExitCode;
  }
  std::fprintf(stderr, "guard probe: the guard did not detect an unoptimised build\n");
  return 0;
}
