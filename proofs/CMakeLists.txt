# Symbolic proof checks (docs/verification.md, proofs/*.md): one GiNaC program per identity document, each a ctest
# with label `proofs`. A program that finds a mismatch exits 1 and fails its test.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC IMPORTED_TARGET ginac)
if(NOT GINAC_FOUND)
  message(FATAL_ERROR "UUVSMC_BUILD_PROOFS needs GiNaC (Debian package libginac-dev, pkg-config module `ginac`); "
                      "configure with -DUUVSMC_BUILD_PROOFS=OFF to build without the proof checks")
endif()

set(UUVSMC_PROOFS lyapunov_p vdot_decomposition det_pi1 observer_reduced time_bounds vdot_family observer_sliding)
foreach(proof IN LISTS UUVSMC_PROOFS)
  add_executable(proof_${proof} ${proof}.cpp)
  target_compile_features(proof_${proof} PRIVATE cxx_std_20)
  target_link_libraries(proof_${proof} PRIVATE uuvsmc PkgConfig::GINAC uuvsmc_warnings)
  add_test(NAME proof_${proof} COMMAND proof_${proof})
  set_tests_properties(proof_${proof} PROPERTIES LABELS proofs TIMEOUT 120)
endforeach()
