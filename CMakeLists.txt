cmake_minimum_required(VERSION 3.22)
project(uuvsmc VERSION 0.1.0 LANGUAGES CXX)

# ---------------------------------------------------------------------------------------------------------------------
# Options (all prefixed UUVSMC_)
option(UUVSMC_BUILD_TESTS "Build the Boost.Test unit tests (label unit)" ON)
option(UUVSMC_BUILD_VERIFICATION "Build the verification suite (label verification)" ON)
option(UUVSMC_BUILD_PROOFS "Build the symbolic proof checks (label proofs, needs GiNaC)" ON)
option(UUVSMC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(UUVSMC_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(UUVSMC_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
set(UUVSMC_UNIT_TEST_AREAS "" CACHE STRING
    "The tests/<area> folders to build as unit tests, a ;-list (empty: all); CI's sanitizer pass builds a subset")
option(UUVSMC_BUILD_FUZZERS "Build the libFuzzer targets of fuzz/ (needs clang; label fuzz; fuzz/README.md)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---------------------------------------------------------------------------------------------------------------------
# Dependencies (Debian 12 packages; see scripts/setup.sh)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)  # exact rational verdicts (verify/exact.hpp)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)  # the campaign store (campaign/store.hpp)
pkg_check_modules(LIBCRYPTO REQUIRED IMPORTED_TARGET libcrypto)  # SHA-256 of campaign files (OpenSSL EVP)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)  # counter-based RNG of campaigns (header-only)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only parts: Boost.Interval
find_package(Pagmo REQUIRED)  # the PSO baseline of the gain synthesis (tune/pso.hpp; Debian's libpagmo-dev)

# Python (optional): the `uuvsmc` module (python/, docs/python.md) for Debian's /usr/bin/python3 with numpy and
# pybind11 (pybind11-dev python3-dev python3-numpy). AUTO builds it when they are found (not in sanitizer or fuzz
# builds, whose instrumented library a plain interpreter cannot load), ON requires them, OFF leaves it out.
set(UUVSMC_BUILD_PYTHON AUTO CACHE STRING "Build the Python module: AUTO (when pybind11 and numpy are found), ON or OFF")
set_property(CACHE UUVSMC_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(UUVSMC_HAVE_PYTHON OFF)
if(UUVSMC_BUILD_PYTHON STREQUAL "ON" OR (UUVSMC_BUILD_PYTHON STREQUAL "AUTO" AND NOT UUVSMC_SANITIZE
                                           AND NOT UUVSMC_BUILD_FUZZERS))
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, not a python3 that comes first on PATH (pyenv, venv)
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  set(uuvsmc_numpy_rc 1)
  if(Python3_FOUND)
    execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE uuvsmc_numpy_rc
                    OUTPUT_QUIET ERROR_QUIET)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND AND uuvsmc_numpy_rc EQUAL 0)
    set(UUVSMC_HAVE_PYTHON ON)
  elseif(UUVSMC_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "UUVSMC_BUILD_PYTHON=ON needs Python 3 with numpy and pybind11 (scripts/setup.sh)")
  else()
    message(STATUS "Python module not built (needs pybind11-dev python3-dev python3-numpy)")
  endif()
endif()

# MPI (optional): campaign::RunOnMpi across the ranks of an mpirun job (campaign/executor.hpp); AUTO builds it when
# MPI is found (Debian's OpenMPI: libopenmpi-dev openmpi-bin), ON requires it, OFF leaves it out (RunOnMpi is then
# RunOnThreads).
set(UUVSMC_WITH_MPI AUTO CACHE STRING "Build the MPI campaign executor: AUTO (when MPI is found), ON or OFF")
set_property(CACHE UUVSMC_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
set(UUVSMC_HAVE_MPI OFF)
if(UUVSMC_WITH_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(UUVSMC_HAVE_MPI ON)
elseif(NOT UUVSMC_WITH_MPI STREQUAL "OFF")
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(UUVSMC_HAVE_MPI ON)
  endif()
endif()

add_library(uuvsmc_warnings INTERFACE)
target_compile_options(uuvsmc_warnings INTERFACE -Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion
                                                 -Wshadow -Wnon-virtual-dtor -Wold-style-cast)
if(UUVSMC_WARNINGS_AS_ERRORS)
  target_compile_options(uuvsmc_warnings INTERFACE -Werror)
endif()

if(UUVSMC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------------------------------------------------
# The library: one target, its sources grouped by area (src/<area>/ mirrors include/uuvsmc/<area>/).
set(UUVSMC_AREAS core model scenario observer control sim metrics verify registry tune io app campaign report)
set(UUVSMC_SOURCES)
foreach(area IN LISTS UUVSMC_AREAS)
  file(GLOB area_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/*.cpp)
  list(APPEND UUVSMC_SOURCES ${area_sources})
endforeach()

# The report's assets (docs/report.md): plotly.js's partial bundles basic, cartesian and gl3d (each page embeds the
# smallest that draws its traces), pinned in tools/report/package-lock.json and installed there by scripts/setup.sh
# (npm ci), embedded into the library at build time with the renderer and the style of src/report/ (an assembler
# source of .incbin directives), so `uuvsmc report` needs no network and no file at run time.
set(uuvsmc_report_assets ${CMAKE_CURRENT_SOURCE_DIR}/src/report/report.js ${CMAKE_CURRENT_SOURCE_DIR}/src/report/report.css)
foreach(bundle IN ITEMS basic cartesian gl3d)
  string(TOUPPER ${bundle} upper)
  set(UUVSMC_PLOTLY_${upper}_JS
      ${CMAKE_CURRENT_SOURCE_DIR}/tools/report/node_modules/plotly.js-${bundle}-dist-min/plotly-${bundle}.min.js
      CACHE FILEPATH "plotly-${bundle}.min.js embedded into uuvsmc report's pages")
  if(NOT EXISTS ${UUVSMC_PLOTLY_${upper}_JS})
    message(FATAL_ERROR "plotly.js (${bundle}) not found at ${UUVSMC_PLOTLY_${upper}_JS}: run scripts/setup.sh (it runs "
                        "npm ci in tools/report), or set UUVSMC_PLOTLY_${upper}_JS")
  endif()
  list(APPEND uuvsmc_report_assets ${UUVSMC_PLOTLY_${upper}_JS})
endforeach()
enable_language(ASM)
configure_file(cmake/report_assets.S.in ${CMAKE_CURRENT_BINARY_DIR}/report_assets.S @ONLY)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/report_assets.S PROPERTIES
                            OBJECT_DEPENDS "${uuvsmc_report_assets}")
list(APPEND UUVSMC_SOURCES ${CMAKE_CURRENT_BINARY_DIR}/report_assets.S)

add_library(uuvsmc SHARED ${UUVSMC_SOURCES})
add_library(uuvsmc::uuvsmc ALIAS uuvsmc)
target_compile_features(uuvsmc PUBLIC cxx_std_20)
target_compile_options(uuvsmc PRIVATE -fno-semantic-interposition)
target_include_directories(uuvsmc PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                         $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
                                         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# MPI comes before Ipopt on the link line: Debian's Ipopt links the sequential MUMPS, whose stub libmpiseq defines
# MPI_Init_thread, MPI_Comm_rank, … as well; the loader binds each symbol to the first library that defines it, in
# the order of the NEEDED entries, so libmpi must precede libipopt (src/campaign/executor_mpi.cpp checks it).
# The libraries only (not the target MPI::MPI_CXX): MPI's include directories and flags reach
# src/campaign/executor_mpi.cpp alone (below), so the other sources compile exactly as in a build without MPI.
set(UUVSMC_MPI_LINK)
if(UUVSMC_HAVE_MPI)
  set(UUVSMC_MPI_LINK ${MPI_CXX_LIBRARIES})
endif()
target_link_libraries(uuvsmc PUBLIC Eigen3::Eigen PkgConfig::GMP Boost::boost
                             PRIVATE ${UUVSMC_MPI_LINK}
                                     SUNDIALS::cvode_shared SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
                                     PkgConfig::IPOPT $<LINK_ONLY:Pagmo::pagmo> PkgConfig::SQLITE3 PkgConfig::LIBCRYPTO yaml-cpp
                                     nlohmann_json::nlohmann_json fmt::fmt Boost::boost
                                     $<BUILD_INTERFACE:uuvsmc_warnings>)
target_include_directories(uuvsmc SYSTEM PRIVATE ${RANDOM123_INCLUDE_DIR})
set_target_properties(uuvsmc PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
if(UUVSMC_HAVE_MPI)
  # Only src/campaign/executor_mpi.cpp sees MPI (the C API; the deprecated C++ bindings are skipped).
  set(uuvsmc_mpi_options ${MPI_CXX_COMPILE_OPTIONS})
  foreach(dir IN LISTS MPI_CXX_INCLUDE_DIRS)
    list(APPEND uuvsmc_mpi_options -isystem ${dir})  # a system header: its macros are not warned about
  endforeach()
  set_source_files_properties(src/campaign/executor_mpi.cpp PROPERTIES
                              COMPILE_DEFINITIONS "UUVSMC_HAVE_MPI=1;OMPI_SKIP_MPICXX=1;MPICH_SKIP_MPICXX=1"
                              COMPILE_OPTIONS "${uuvsmc_mpi_options}")
endif()

# Build information recorded in every report.
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE UUVSMC_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT UUVSMC_GIT_DESCRIBE)
  set(UUVSMC_GIT_DESCRIBE "unknown")
endif()
configure_file(cmake/build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/uuvsmc/build_info.hpp @ONLY)

# ---------------------------------------------------------------------------------------------------------------------
# The executable.
file(GLOB UUVSMC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(uuvsmc_cli ${UUVSMC_CLI_SOURCES})
set_target_properties(uuvsmc_cli PROPERTIES OUTPUT_NAME uuvsmc)
target_include_directories(uuvsmc_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(uuvsmc_cli PRIVATE uuvsmc CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt yaml-cpp
                                         uuvsmc_warnings)

# ---------------------------------------------------------------------------------------------------------------------
# Tests: one Boost.Test executable per area (tests/<area>/*_test.cpp), label unit.
if(UUVSMC_BUILD_TESTS OR UUVSMC_BUILD_VERIFICATION OR UUVSMC_BUILD_PROOFS OR UUVSMC_BUILD_FUZZERS)
  enable_testing()
endif()

if(UUVSMC_BUILD_TESTS OR UUVSMC_BUILD_VERIFICATION)
  find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)
  # uuvsmc_add_boost_test(NAME SOURCES... [LABELS ...]): one executable, one ctest entry.
  function(uuvsmc_add_boost_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LABELS;LIBS" ${ARGN})
    # One generated translation unit per executable defines BOOST_TEST_MODULE (and so main); test files only
    # include <boost/test/unit_test.hpp>.
    set(main_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_main.cpp)
    file(WRITE ${main_file}.in "#define BOOST_TEST_MODULE ${name}\n#include <boost/test/unit_test.hpp>\n")
    configure_file(${main_file}.in ${main_file} COPYONLY)
    add_executable(${name} ${main_file} ${ARG_SOURCES})
    target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
                                               UUVSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               UUVSMC_CLI_PATH="$<TARGET_FILE:uuvsmc_cli>")
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${name} PRIVATE uuvsmc Boost::unit_test_framework nlohmann_json::nlohmann_json
                                          yaml-cpp fmt::fmt uuvsmc_warnings ${ARG_LIBS})
    # Test cases labelled "slow" (whole scenarios, campaigns or CLI loops: about a second or more each in Release)
    # run in the Release pass only; under the sanitizers (10-20x slower) they would dominate CI's time, and the
    # code they reach is reached by the shorter cases too.
    set(run_filter)
    if(UUVSMC_SANITIZE)
      set(run_filter "--run_test=!@slow")
    endif()
    add_test(NAME ${name} COMMAND ${name} --log_level=warning --report_level=short ${run_filter})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  endfunction()
endif()

if(UUVSMC_BUILD_TESTS)
  file(GLOB UUVSMC_TEST_AREAS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/tests
       ${CMAKE_CURRENT_SOURCE_DIR}/tests/*)
  foreach(area IN LISTS UUVSMC_TEST_AREAS)
    if(UUVSMC_UNIT_TEST_AREAS AND NOT area IN_LIST UUVSMC_UNIT_TEST_AREAS)
      continue()
    endif()
    if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area} AND NOT area MATCHES "^(support|install)$")
      file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/${area}/*_test.cpp)
      if(test_sources)
        # tests/verify/exact_oracle_test.cpp checks the exact verdicts against GiNaC's rationals (the oracle).
        if(area STREQUAL "verify")
          pkg_check_modules(GINAC_ORACLE IMPORTED_TARGET ginac)
          if(NOT GINAC_ORACLE_FOUND)
            list(FILTER test_sources EXCLUDE REGEX "exact_oracle_test\\.cpp$")
            message(STATUS "GiNaC not found: tests/verify/exact_oracle_test.cpp is not built")
          endif()
        endif()
        set(area_labels unit)
        if(area STREQUAL "tune_robust")
          set(area_labels tune)  # robust tuning and the PSO baseline (tens of seconds; no hot-path or parser code)
        endif()
        uuvsmc_add_boost_test(test_${area} SOURCES ${test_sources} LABELS ${area_labels})
        add_dependencies(test_${area} uuvsmc_cli)
        if(area STREQUAL "verify" AND GINAC_ORACLE_FOUND)
          target_link_libraries(test_${area} PRIVATE PkgConfig::GINAC_ORACLE)
        endif()
      endif()
    endif()
  endforeach()
  # GCC 12's -Wmaybe-uninitialized misfires inside libstdc++'s <regex> at -O1 with the sanitizers (CI's ASan build):
  # the one test that parses docs/paper_errors.md with std::regex.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set_source_files_properties(tests/verify/audit_test.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
  endif()
  add_subdirectory(tests/install)
  # The example campaign at full size (minutes): label campaign-long, and verification-long so that every run that
  # leaves the long checks out (scripts/test.sh, CI) leaves it out too.
  add_test(NAME campaign_s1_robustness_long
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/campaign/long_campaign.sh $<TARGET_FILE:uuvsmc_cli>
                   ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/campaign-long)
  set_tests_properties(campaign_s1_robustness_long PROPERTIES LABELS "campaign-long;verification-long" TIMEOUT 3600)
  # The report's pages in headless Chromium (tests/report/browser.test.mjs, node's test runner, playwright-core
  # from tools/report): label report, in the default run (about 30 s).
  find_program(UUVSMC_NODE NAMES node nodejs)
  if(UUVSMC_NODE)
    add_test(NAME report_browser COMMAND ${UUVSMC_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/tests/report/browser.test.mjs)
    set_tests_properties(report_browser PROPERTIES LABELS report TIMEOUT 900
                         ENVIRONMENT "UUVSMC_CLI=$<TARGET_FILE:uuvsmc_cli>;UUVSMC_REPORT_WORK=${CMAKE_CURRENT_BINARY_DIR}/report-browser;UUVSMC_NODE_MODULES=${CMAKE_CURRENT_SOURCE_DIR}/tools/report/node_modules")
    # The same pages in Firefox (tests/report/firefox.test.mjs, puppeteer-core over WebDriver BiDi driving Debian's
    # firefox-esr): label report, in the default run (about 25 s).
    find_program(UUVSMC_FIREFOX NAMES firefox-esr firefox)
    if(UUVSMC_FIREFOX)
      add_test(NAME report_firefox COMMAND ${UUVSMC_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/tests/report/firefox.test.mjs)
      set_tests_properties(report_firefox PROPERTIES LABELS report TIMEOUT 600
                           ENVIRONMENT "UUVSMC_CLI=$<TARGET_FILE:uuvsmc_cli>;UUVSMC_REPORT_WORK=${CMAKE_CURRENT_BINARY_DIR}/report-firefox;UUVSMC_NODE_MODULES=${CMAKE_CURRENT_SOURCE_DIR}/tools/report/node_modules;UUVSMC_FIREFOX=${UUVSMC_FIREFOX}")
    else()
      message(WARNING "firefox-esr not found: the report's Firefox test (report_firefox) is not registered; run "
                      "scripts/setup.sh")
    endif()
  else()
    message(WARNING "node not found: the report's browser tests (label report) are not registered; run scripts/setup.sh")
  endif()
  if(UUVSMC_HAVE_MPI)
    add_subdirectory(tests/mpi)  # programs run under mpirun by ctest (label mpi)
  endif()
endif()

if(UUVSMC_BUILD_VERIFICATION AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/verification/CMakeLists.txt)
  add_subdirectory(verification)
endif()
if(UUVSMC_BUILD_PROOFS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/proofs/CMakeLists.txt)
  add_subdirectory(proofs)
endif()
if(UUVSMC_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
if(UUVSMC_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(UUVSMC_HAVE_PYTHON)
  add_subdirectory(python)
endif()

# ---------------------------------------------------------------------------------------------------------------------
# Install and export: find_package(uuvsmc) gives uuvsmc::uuvsmc.
install(TARGETS uuvsmc EXPORT uuvsmcTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS uuvsmc_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/uuvsmc DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/uuvsmc/build_info.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/uuvsmc)
install(EXPORT uuvsmcTargets NAMESPACE uuvsmc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uuvsmc)
configure_package_config_file(cmake/uuvsmcConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/uuvsmcConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uuvsmc)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/uuvsmcConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/uuvsmcConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/uuvsmcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/uuvsmc)
