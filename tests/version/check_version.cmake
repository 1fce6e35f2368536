# cmake -DVERSION=X.Y.Z -DMLEI=<mlei binary> -DSOURCE_DIR=<repo> [-DPYTHON=<python> -DPYTHONPATH=<dir>]
#       -P check_version.cmake
# Fails unless every place that states mlei's version states VERSION, the CMake project's.
function(expect what found)
  if(NOT found STREQUAL VERSION)
    message(FATAL_ERROR "${what} says '${found}', the CMake project (CMakeLists.txt) ${VERSION}: bump them together "
                        "(CHANGELOG.md, \"Versioning\")")
  endif()
  message(STATUS "${what}: ${found}")
endfunction()

execute_process(COMMAND ${MLEI} --version OUTPUT_VARIABLE out RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^mlei ([0-9]+\\.[0-9]+\\.[0-9]+)$")
  message(FATAL_ERROR "mlei --version printed '${out}' (exit ${rc}), not 'mlei X.Y.Z'")
endif()
expect("mlei --version" "${CMAKE_MATCH_1}")

file(READ ${SOURCE_DIR}/python/mlei/__init__.py init)
if(NOT init MATCHES "\n__version__ = \"([^\"]*)\"")
  message(FATAL_ERROR "python/mlei/__init__.py sets no __version__ = \"X.Y.Z\"")
endif()
expect("python/mlei/__init__.py" "${CMAKE_MATCH_1}")

if(PYTHON)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PYTHONPATH} ${PYTHON} -c
                          "import mlei; print(mlei.__version__)"
                  OUTPUT_VARIABLE out RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "import mlei failed (exit ${rc})")
  endif()
  expect("mlei.__version__ (the built package)" "${out}")
endif()

# The newest entry of the changelog (Keep a Changelog: "## [X.Y.Z] - YYYY-MM-DD", after "## [Unreleased]").
file(STRINGS ${SOURCE_DIR}/CHANGELOG.md headings REGEX "^## \\[")
set(newest "")
foreach(h IN LISTS headings)
  if(NOT h MATCHES "Unreleased")
    string(REGEX REPLACE "^## \\[([^]]*)\\].*" "\\1" newest "${h}")
    if(NOT h MATCHES "^## \\[[^]]*\\] - [0-9][0-9][0-9][0-9]-[0-9][0-9]-[0-9][0-9]$")
      message(FATAL_ERROR "CHANGELOG.md: '${h}' is not '## [X.Y.Z] - YYYY-MM-DD'")
    endif()
    break()
  endif()
endforeach()
expect("CHANGELOG.md (its newest entry)" "${newest}")
