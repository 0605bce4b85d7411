# Google Benchmark programs (docs/architecture.md: never a test gate). Added by the top-level CMakeLists.txt when
# UUVSMC_BUILD_BENCHMARKS is ON. scripts/bench.sh builds them in Release and writes the report; ctest runs each
# once (benchmarks_dry_run, label unit) so that none rots, without looking at a single time.
find_package(benchmark REQUIRED)  # Debian 12: libbenchmark-dev 1.7.1

# The flags the benchmark translation units are compiled with, recorded in every report.
string(TOUPPER "${CMAKE_BUILD_TYPE}" uuvsmc_bench_build_type_upper)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${uuvsmc_bench_build_type_upper}}" uuvsmc_bench_cxx_flags)

set(uuvsmc_bench_support
    ${CMAKE_CURRENT_SOURCE_DIR}/support/alloc_hook.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/bench_main.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/fixtures.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/naive_control.cpp)

# uuvsmc_add_benchmark(NAME SOURCES...): one executable with the shared support code compiled into it (the
# allocation hook must be part of the executable itself, not of a library the linker could drop).
function(uuvsmc_add_benchmark name)
  add_executable(${name} ${ARGN} ${uuvsmc_bench_support})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE UUVSMC_BENCH_CXX_FLAGS="${uuvsmc_bench_cxx_flags}")
  target_link_libraries(${name} PRIVATE uuvsmc benchmark::benchmark uuvsmc_warnings)
  # The hook's malloc & co. must be the process's: export them from the executable.
  set_target_properties(${name} PROPERTIES ENABLE_EXPORTS ON)
endfunction()

uuvsmc_add_benchmark(uuvsmc_bench_step bm_control.cpp bm_pieces.cpp)
uuvsmc_add_benchmark(uuvsmc_bench_runs bm_runs.cpp)

# Accuracy and work of each plant integrator against a fine RK4 reference (not a benchmark, not in the dry run:
# about a minute; scripts/bench.sh runs it with ACCURACY=1).
add_executable(uuvsmc_bench_accuracy accuracy.cpp)
target_link_libraries(uuvsmc_bench_accuracy PRIVATE uuvsmc uuvsmc_warnings)

# The guard probe: the guard compiled without optimisation and without NDEBUG must refuse to run.
add_executable(uuvsmc_bench_guard_probe support/guard_probe.cpp)
target_include_directories(uuvsmc_bench_guard_probe PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(uuvsmc_bench_guard_probe PRIVATE -O0 -UNDEBUG)
target_link_libraries(uuvsmc_bench_guard_probe PRIVATE uuvsmc_warnings)

# One ctest entry runs every benchmark once (Google Benchmark 1.7.1 has no --benchmark_dry_run: our main's
# --uuvsmc_dry_run sets a zero minimum time, i.e. one iteration each) and checks the build guard. It fails only
# if a program fails (crash, failed self-check, unknown flag) — never on a time.
add_test(NAME benchmarks_dry_run
         COMMAND ${CMAKE_COMMAND} -DBENCHMARKS=$<TARGET_FILE:uuvsmc_bench_step>|$<TARGET_FILE:uuvsmc_bench_runs>
                 -DGUARD_PROBE=$<TARGET_FILE:uuvsmc_bench_guard_probe> -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/dry_run.cmake)
set_tests_properties(benchmarks_dry_run PROPERTIES LABELS unit TIMEOUT 600)

# Campaign samples on the executors (campaign/executor.hpp): parallel efficiency on 2 threads, throughput of
# paper-s1 samples, MPI ranks against threads (benchmarks/README.md "Campaign executors"; a timing program, run by
# hand, not in the dry run: each mode takes seconds to minutes).
add_executable(uuvsmc_bench_campaign campaign_throughput.cpp)
target_link_libraries(uuvsmc_bench_campaign PRIVATE uuvsmc fmt::fmt uuvsmc_warnings)
