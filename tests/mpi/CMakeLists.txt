# Programs that ctest runs under mpirun on 2 ranks (label mpi; scripts/test.sh runs them with the rest): as root in
# a CI container (--allow-run-as-root), on a machine with fewer cores than ranks (--oversubscribe), over shared
# memory only (btl self,vader; no network interface is probed). UUVSMC_MPIEXEC_FLAGS adds launcher flags.
set(UUVSMC_MPIEXEC_FLAGS "" CACHE STRING "extra flags for mpirun in the mpi tests")
set(UUVSMC_MPIRUN ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe --mca btl self,vader
                  ${UUVSMC_MPIEXEC_FLAGS} ${MPIEXEC_NUMPROC_FLAG} 2)

add_executable(mpi_executor mpi_executor.cpp)
target_link_libraries(mpi_executor PRIVATE uuvsmc uuvsmc_warnings)
add_test(NAME mpi_executor COMMAND ${UUVSMC_MPIRUN} $<TARGET_FILE:mpi_executor>)
set_tests_properties(mpi_executor PROPERTIES LABELS mpi TIMEOUT 300)

# The campaign under mpirun: its result files equal those of one plain 1-thread process, byte for byte.
add_test(NAME campaign_mpi_hash
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:uuvsmc_cli> "-DMPIRUN=${UUVSMC_MPIRUN}"
                 -DCAMPAIGN=${CMAKE_CURRENT_SOURCE_DIR}/campaign_smoke.yaml
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/campaign_hash
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/campaign_hash.cmake)
set_tests_properties(campaign_mpi_hash PROPERTIES LABELS mpi TIMEOUT 600)
