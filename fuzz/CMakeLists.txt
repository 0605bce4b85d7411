# libFuzzer targets (fuzz/README.md): configured only with -DUUVSMC_BUILD_FUZZERS=ON and clang, in a build folder
# of their own (build-fuzz). The sources the targets exercise (the YAML parsers, the validation of gains and
# scenarios, the experiment and `simulate` of the command line, the campaign file's parser) are compiled once more,
# instrumented for libFuzzer's coverage, ASan and UBSan; the rest of what they link (the areas up to registry:
# vehicle, controllers, observers, the closed loop that the registry instantiates; verify and campaign, which
# `uuvsmc campaign` reaches) is compiled plainly at -O0, for build time: it runs only as far as the validation calls
# it. tune and the reports are not needed.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "UUVSMC_BUILD_FUZZERS needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

set(UUVSMC_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

set(uuvsmc_fuzz_instrumented)
foreach(file IN ITEMS io/read_file.cpp io/gains_yaml.cpp io/scenario_yaml.cpp io/vehicle_yaml.cpp io/assumptions_yaml.cpp
                      core/schedule.cpp
                      control/gains.cpp control/gains_pid.cpp observer/gains.cpp scenario/scenario.cpp scenario/path.cpp
                      app/experiment.cpp cli/cmd_simulate.cpp cli/cmd_show.cpp
                      campaign/spec.cpp campaign/sample.cpp cli/cmd_campaign.cpp)
  list(APPEND uuvsmc_fuzz_instrumented ${PROJECT_SOURCE_DIR}/src/${file})
endforeach()
set(uuvsmc_fuzz_plain ${PROJECT_SOURCE_DIR}/src/io/output.cpp)
# campaign (the command line reaches `uuvsmc campaign`) needs verify's bounds, SQLite, OpenSSL and Random123.
foreach(area IN ITEMS core model scenario observer control sim metrics registry verify campaign)
  file(GLOB area_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${area}/*.cpp)
  list(APPEND uuvsmc_fuzz_plain ${area_sources})
endforeach()
# A campaign's bound_ok certifies each sample (Theorem 2, its split search by Ipopt) under certify mode's derived
# assumptions (app/certify_defaults.cpp).
list(APPEND uuvsmc_fuzz_plain ${PROJECT_SOURCE_DIR}/src/app/certify_defaults.cpp)
list(REMOVE_ITEM uuvsmc_fuzz_plain ${uuvsmc_fuzz_instrumented})

foreach(lib IN ITEMS uuvsmc_fuzz_plain uuvsmc_fuzz_instrumented)
  add_library(${lib} STATIC ${${lib}})
  target_compile_features(${lib} PUBLIC cxx_std_20)
  target_include_directories(${lib} PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include
                                           ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${lib} PUBLIC Eigen3::Eigen SUNDIALS::cvode_shared SUNDIALS::arkode_shared
                                      SUNDIALS::nvecserial_shared yaml-cpp nlohmann_json::nlohmann_json fmt::fmt
                                      Boost::boost CLI11::CLI11 PkgConfig::GMP PkgConfig::IPOPT PkgConfig::SQLITE3
                                      PkgConfig::LIBCRYPTO
                               PRIVATE uuvsmc_warnings)
  target_include_directories(${lib} SYSTEM PRIVATE ${RANDOM123_INCLUDE_DIR})
endforeach()
target_compile_options(uuvsmc_fuzz_plain PRIVATE -O0 -g0)
target_compile_options(uuvsmc_fuzz_instrumented PUBLIC ${UUVSMC_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
# The two libraries call each other (registry ↔ gains validation); one link group resolves both ways.
target_link_libraries(uuvsmc_fuzz_instrumented PUBLIC uuvsmc_fuzz_plain)
target_link_libraries(uuvsmc_fuzz_plain INTERFACE uuvsmc_fuzz_instrumented)

# The short fixed budget of the ctest label fuzz (CI): deterministic seed, a 5 s hang limit, new inputs written to
# a scratch corpus in the build folder (the committed corpus is only read), findings saved there as crash-*,
# timeout-*, leak-*.
set(UUVSMC_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzz target runs under ctest (label fuzz)")

foreach(target gains scenario cli campaign)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE uuvsmc_fuzz_instrumented uuvsmc_warnings)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer ${UUVSMC_FUZZ_SANITIZERS})
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${target})
  file(MAKE_DIRECTORY ${work}/corpus ${work}/artifacts)
  add_test(NAME fuzz_${target}
           COMMAND fuzz_${target} -seed=1 -max_total_time=${UUVSMC_FUZZ_SECONDS} -timeout=5 -rss_limit_mb=2048
                   -max_len=4096 -print_final_stats=1 -dict=${CMAKE_CURRENT_SOURCE_DIR}/dict/${target}.dict
                   -artifact_prefix=${work}/artifacts/ ${work}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT 300
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
