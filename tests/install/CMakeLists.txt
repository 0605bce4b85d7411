# Install the library into a scratch prefix, then configure, build and run a consumer project that finds it with
# find_package(uuvsmc). Runs as one ctest entry (label unit).
# Skipped in sanitizer builds: the consumer is built without the sanitizer runtime the library then needs.
if(UUVSMC_SANITIZE)
  return()
endif()
set(UUVSMC_INSTALL_TEST_DIR ${CMAKE_BINARY_DIR}/install_test)
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/tests/install/consumer
                 -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK_DIR=${UUVSMC_INSTALL_TEST_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS unit)
