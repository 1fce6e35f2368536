# The figure scripts of python/, with the standard library's unittest. Debian's python3 first: it
# has python3-matplotlib and python3-numpy (scripts/setup.sh installs them).
find_program(MLEI_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT MLEI_SYSTEM_PYTHON)
  find_program(MLEI_SYSTEM_PYTHON python3)
endif()
if(MLEI_SYSTEM_PYTHON)
  add_test(NAME python.plot_map COMMAND ${MLEI_SYSTEM_PYTHON} -m unittest -v test_plot_map
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.plot_map PROPERTIES ENVIRONMENT "MLEI_PYTHON_DIR=${PROJECT_SOURCE_DIR}/python"
                                                  LABELS no-sanitize TIMEOUT 300)
  add_test(NAME python.plot_reality_gap COMMAND ${MLEI_SYSTEM_PYTHON} -m unittest -v test_plot_reality_gap
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.plot_reality_gap PROPERTIES ENVIRONMENT "MLEI_PYTHON_DIR=${PROJECT_SOURCE_DIR}/python"
                                                          LABELS no-sanitize TIMEOUT 300)
  add_test(NAME python.hexapod_calibration COMMAND ${MLEI_SYSTEM_PYTHON} -m unittest -v test_hexapod_calibration
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.hexapod_calibration PROPERTIES
                       ENVIRONMENT "MLEI_SCRIPTS_DIR=${PROJECT_SOURCE_DIR}/scripts" LABELS no-sanitize TIMEOUT 300)
endif()
if(MLEI_SYSTEM_PYTHON AND TARGET mlei_cli AND MLEI_WITH_HEXAPOD)
  add_test(NAME python.session_client COMMAND ${MLEI_SYSTEM_PYTHON} -m unittest -v test_session_client
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.session_client PROPERTIES ENVIRONMENT "MLEI_BINARY=$<TARGET_FILE:mlei_cli>"
                                                        LABELS no-sanitize TIMEOUT 300)
endif()

# The Python package (python/mlei), with pytest: each file against closed forms and against the
# C++ library's own results (through the command line) for the same seeds.
if(TARGET mlei_python AND TARGET mlei_cli)
  file(GLOB package_tests ${CMAKE_CURRENT_SOURCE_DIR}/package/test_*.py)
  foreach(test_file ${package_tests})
    get_filename_component(name ${test_file} NAME_WE)
    # A temporary folder of its own: pytest sessions that ctest -j runs at once would otherwise share
    # /tmp/pytest-of-<user>, where each one's cleanup of the older numbered folders can race the others.
    add_test(NAME python.package.${name} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                                 --basetemp=${CMAKE_CURRENT_BINARY_DIR}/pytest-${name} ${test_file}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/package)
    set_tests_properties(python.package.${name} PROPERTIES
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MLEI_BINARY=$<TARGET_FILE:mlei_cli>;MLEI_SHARED_DIR=${MLEI_SHARED_DIR}"
      LABELS no-sanitize TIMEOUT 600)
  endforeach()
endif()

# The BO benchmark suite's driver (bench/bo/compare.py) with mlei's runner, on a small budget.
if(TARGET mlei_python AND MLEI_BUILD_BENCHMARKS AND MLEI_SYSTEM_PYTHON)  # bench/ comes after tests/
  add_test(NAME python.bo_suite COMMAND ${MLEI_SYSTEM_PYTHON} -m unittest -v test_bo_suite
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.bo_suite PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MLEI_BO_SUITE_RUNNER=$<TARGET_FILE:bo_suite_mlei>"
    LABELS no-sanitize TIMEOUT 600)
endif()
