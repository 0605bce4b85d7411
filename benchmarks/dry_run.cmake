# ctest benchmarks_dry_run: runs every benchmark program once with --uuvsmc_dry_run and checks the build guard.
#   cmake -DBENCHMARKS="a|b" -DGUARD_PROBE=p -P dry_run.cmake
# Fails when a program exits non-zero (a crash, a failed self-check such as naive ≠ library, an unknown flag),
# never because of a time.
string(REPLACE "|" ";" benchmarks "${BENCHMARKS}")
foreach(program IN LISTS benchmarks)
  message(STATUS "dry run: ${program}")
  execute_process(COMMAND ${program} --uuvsmc_dry_run --benchmark_counters_tabular=true RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "dry run of ${program} failed (exit ${rc})")
  endif()
endforeach()

execute_process(COMMAND ${GUARD_PROBE} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 3 OR NOT err MATCHES "refusing to run")
  message(FATAL_ERROR "build guard: an unoptimised probe was not refused (exit ${rc}): ${err}")
endif()
message(STATUS "build guard: an unoptimised build is refused (exit ${rc})")
