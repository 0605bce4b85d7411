// The custom main of the benchmark executables (see bench_common.hpp and build_guard.hpp).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bench_common.hpp"
#include "build_guard.hpp"
#include "uuvsmc/build_info.hpp"

#ifndef UUVSMC_BENCH_CXX_FLAGS
#define UUVSMC_BENCH_CXX_FLAGS "unknown"
#endif

namespace uuvsmc::bench {
namespace {

bool g_failed = false;
bool g_dry_run = false;

constexpr const char* kDryRunFlag = "--uuvsmc_dry_run";

}  // namespace

void ReportFailure(const std::string& what) {
  g_failed = true;
  std::fprintf(stderr, "uuvsmc benchmarks: SELF-CHECK FAILED: %s\n", what.c_str());
}

bool AnyFailure() noexcept { return g_failed; }
bool DryRun() noexcept { return g_dry_run; }

int Main(int argc, char** argv) {
  // Strip our own flag; Google Benchmark rejects unknown ones.
  std::vector<char*> args;
  args.reserve(static_cast<std::size_t>(argc) + 3);
  for (int i = 0; i < argc; ++i) {
    if (i > 0 && std::strcmp(argv[i], kDryRunFlag) == 0) {
      g_dry_run = true;
    } else {
      args.push_back(argv[i]);
    }
  }
  if (!kOptimisedBuild && !g_dry_run) {
    std::fprintf(stderr, "%s\n", kGuardMessage);
    return kGuardExitCode;
  }
  // Google Benchmark 1.7.1 has no --benchmark_dry_run: a minimum time of 0 s stops every benchmark after its
  // first iteration, and one repetition. Appended last, so they override the caller's flags.
  std::string min_time = "--benchmark_min_time=0";
  std::string repetitions = "--benchmark_repetitions=1";
  if (g_dry_run) {
    args.push_back(min_time.data());
    args.push_back(repetitions.data());
    std::fprintf(stderr, "uuvsmc benchmarks: dry run: one iteration of each benchmark; the times are not "
                         "measurements\n");
  }
  int n = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 2;

  benchmark::AddCustomContext("uuvsmc_version", build_info::kVersion);
  benchmark::AddCustomContext("uuvsmc_git", build_info::kGitDescribe);
  benchmark::AddCustomContext("uuvsmc_build_type", build_info::kBuildType);
  benchmark::AddCustomContext("uuvsmc_compiler", build_info::kCompiler);
  benchmark::AddCustomContext("uuvsmc_cxx_flags", UUVSMC_BENCH_CXX_FLAGS);
  benchmark::AddCustomContext("uuvsmc_optimised_build", kOptimisedBuild ? "true" : "false");
  benchmark::AddCustomContext("uuvsmc_dry_run", g_dry_run ? "true" : "false");

  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return AnyFailure() ? 1 : 0;
}

}  // namespace uuvsmc::bench

int main(int argc, char** argv) { return uuvsmc::bench::Main(argc, argv); }
