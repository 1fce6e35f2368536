# The installed package as a user's project sees it (README, "From another CMake project"): the
# build installed into a temporary prefix, examples/ask_tell configured, built and run against it,
# and find_package's components loading what they say and no more.
add_test(NAME install.example_project
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work -DGENERATOR=${CMAKE_GENERATOR}
                 -DWITH_HEXAPOD=${MLEI_WITH_HEXAPOD} -DWITH_MPI=${MLEI_WITH_MPI}
                 -DWITH_PYTHON=${MLEI_BUILD_PYTHON} -DPYTHON=${Python_EXECUTABLE}
                 -DPYTHON_INSTALL_DIR=${MLEI_PYTHON_INSTALL_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/example_project.cmake)
set_tests_properties(install.example_project PROPERTIES LABELS no-sanitize TIMEOUT 900)
