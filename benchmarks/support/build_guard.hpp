/// @file
/// The build guard of the benchmark executables: timings of an unoptimised build are meaningless, so main()
/// refuses to measure unless this translation unit was compiled with NDEBUG and optimisation (__OPTIMIZE__ is
/// defined by GCC and Clang at -O1 and above). A dry run (--uuvsmc_dry_run: one iteration each, to check that
/// nothing rots) is allowed in any build.
#pragma once

namespace uuvsmc::bench {

#if defined(NDEBUG) && defined(__OPTIMIZE__)
inline constexpr bool kOptimisedBuild = true;
#else
inline constexpr bool kOptimisedBuild = false;
#endif

/// The message printed (to stderr) when the guard refuses.
inline constexpr const char* kGuardMessage =
    "uuvsmc benchmarks: refusing to run: this executable was built without optimisation (NDEBUG and "
    "__OPTIMIZE__ must both be defined; configure with -DCMAKE_BUILD_TYPE=Release, or use scripts/bench.sh). "
    "Pass --uuvsmc_dry_run to run every benchmark once without measuring.";

/// Exit status of a refused run.
inline constexpr int kGuardExitCode = 3;

}  // namespace uuvsmc::bench
