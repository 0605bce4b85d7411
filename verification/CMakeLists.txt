# The paper's claims re-run end to end (label verification). Each test compares two independent computations or a
# committed answer; the long variants carry the label verification-long and are skipped by default
# (UUVSMC_LONG=1 bash scripts/test.sh runs them).
uuvsmc_add_boost_test(verify_integrators SOURCES integrator_crosscheck_test.cpp LABELS verification)

# Every cell of Tables 2 and 3 of the full reproduction (uuvsmc reproduce at its defaults) against the committed
# answers of verification/answers/reproduction.json (RK4, 20 steps per period), and the tolerance sweep.
uuvsmc_add_boost_test(verify_reproduction SOURCES reproduction_answers_test.cpp LABELS verification)
uuvsmc_add_boost_test(verify_tolerance_sweep SOURCES tolerance_sweep_test.cpp LABELS verification-long)
set_tests_properties(verify_tolerance_sweep PROPERTIES TIMEOUT 1800)

# Programs run by hand (documented in verification/README.md and docs/reproduction.md), not ctest gates.
foreach(program generate_answers sensitivity)
  add_executable(uuvsmc_${program} ${program}.cpp)
  target_compile_definitions(uuvsmc_${program} PRIVATE UUVSMC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(uuvsmc_${program} PRIVATE uuvsmc nlohmann_json::nlohmann_json fmt::fmt uuvsmc_warnings)
endforeach()

# The standalone certificate checker (docs/certify.md "Certificates and the checker"): nlohmann-json and GMP's C++
# interface only — no library code — so it re-checks what `uuvsmc verify --certificate` writes independently.
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
add_executable(uuvsmc_check_certificate check_certificate.cpp)
set_target_properties(uuvsmc_check_certificate PROPERTIES OUTPUT_NAME uuvsmc-check-certificate)
target_link_libraries(uuvsmc_check_certificate PRIVATE nlohmann_json::nlohmann_json PkgConfig::GMPXX uuvsmc_warnings)
install(TARGETS uuvsmc_check_certificate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The checker accepts correct certificates and rejects tampered ones (hand-built certificates).
uuvsmc_add_boost_test(verify_certificates SOURCES certificate_test.cpp LABELS verification)
target_compile_definitions(verify_certificates PRIVATE UUVSMC_CHECKER_PATH="$<TARGET_FILE:uuvsmc_check_certificate>")
add_dependencies(verify_certificates uuvsmc_check_certificate uuvsmc_cli)
# `uuvsmc verify --mode certify` end to end; every certificate it writes re-checked by the checker.
uuvsmc_add_boost_test(verify_certify_cli SOURCES certify_cli_test.cpp LABELS verification)
target_compile_definitions(verify_certify_cli PRIVATE UUVSMC_CHECKER_PATH="$<TARGET_FILE:uuvsmc_check_certificate>")
add_dependencies(verify_certify_cli uuvsmc_check_certificate uuvsmc_cli)
set_tests_properties(verify_certify_cli PROPERTIES TIMEOUT 900)
# `uuvsmc tune` constrained by certify mode: its file proven by `verify` and the certificate accepted by the checker.
uuvsmc_add_boost_test(verify_tune_certify SOURCES tune_certify_test.cpp LABELS verification)
target_compile_definitions(verify_tune_certify PRIVATE UUVSMC_CHECKER_PATH="$<TARGET_FILE:uuvsmc_check_certificate>")
add_dependencies(verify_tune_certify uuvsmc_check_certificate uuvsmc_cli)
