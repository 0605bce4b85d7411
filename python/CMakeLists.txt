# The Python module `uuvsmc` (docs/python.md): pybind11 bindings of the library for Debian's /usr/bin/python3, built
# into ${CMAKE_BINARY_DIR}/python/uuvsmc/ (import it with PYTHONPATH=build/python), and its pytest suite (label
# python). Included from the top-level CMakeLists.txt when UUVSMC_BUILD_PYTHON is on.
set(UUVSMC_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/uuvsmc)

# The module links the CLI's own experiment builder, verify command and tune option resolution (src/cli/), so that
# it builds the same experiment, prints the same verdicts and accepts the same tune options for the same inputs.
# NO_EXTRAS: no link-time optimisation (the loop's work is in libuuvsmc.so; LTO only lengthened the link) and no strip.
pybind11_add_module(uuvsmc_python MODULE NO_EXTRAS
                    src/module.cpp src/sim.cpp src/analysis.cpp
                    ${PROJECT_SOURCE_DIR}/src/cli/cmd_simulate.cpp ${PROJECT_SOURCE_DIR}/src/cli/cmd_verify.cpp
                    ${PROJECT_SOURCE_DIR}/src/cli/cmd_certify.cpp ${PROJECT_SOURCE_DIR}/src/cli/cmd_tune.cpp
                    ${PROJECT_SOURCE_DIR}/src/cli/cmd_tune_variants.cpp)
set_target_properties(uuvsmc_python PROPERTIES OUTPUT_NAME _uuvsmc LIBRARY_OUTPUT_DIRECTORY ${UUVSMC_PYTHON_DIR})
target_include_directories(uuvsmc_python PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(uuvsmc_python PRIVATE uuvsmc fmt::fmt nlohmann_json::nlohmann_json uuvsmc_warnings)

# The pure-Python part, copied next to the extension at every build.
set(UUVSMC_PYTHON_FILES __init__.py __init__.pyi py.typed)
set(copies)
foreach(f IN LISTS UUVSMC_PYTHON_FILES)
  add_custom_command(OUTPUT ${UUVSMC_PYTHON_DIR}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/uuvsmc/${f}
                             ${UUVSMC_PYTHON_DIR}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/uuvsmc/${f})
  list(APPEND copies ${UUVSMC_PYTHON_DIR}/${f})
endforeach()
add_custom_target(uuvsmc_python_files ALL DEPENDS ${copies})
add_dependencies(uuvsmc_python uuvsmc_python_files)

# pytest, one ctest entry per test file (label python; the README's test command runs them).
if(UUVSMC_BUILD_TESTS)
  file(GLOB UUVSMC_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS UUVSMC_PYTHON_TESTS)
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python_${test_name} PROPERTIES
                         LABELS python TIMEOUT 300
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;UUVSMC_CLI=$<TARGET_FILE:uuvsmc_cli>;UUVSMC_SOURCE_DIR=${PROJECT_SOURCE_DIR};UUVSMC_PYTHON=${Python3_EXECUTABLE};MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
  endforeach()
  add_dependencies(uuvsmc_python uuvsmc_cli)
endif()
