# One version everywhere (CHANGELOG.md, "Versioning"): the CMake project's, `mlei --version`, the
# Python package's __version__ (the module's, and the installed package's when it is built) and the
# newest entry of CHANGELOG.md.
if(TARGET mlei_cli)
  set(import_python "")
  if(MLEI_BUILD_PYTHON)
    set(import_python ${Python_EXECUTABLE})
  endif()
  add_test(NAME version.agrees
           COMMAND ${CMAKE_COMMAND} -DVERSION=${PROJECT_VERSION} -DMLEI=$<TARGET_FILE:mlei_cli>
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DPYTHON=${import_python}
                   -DPYTHONPATH=${PROJECT_BINARY_DIR}/python -P ${CMAKE_CURRENT_SOURCE_DIR}/check_version.cmake)
  set_tests_properties(version.agrees PROPERTIES TIMEOUT 60)
endif()
