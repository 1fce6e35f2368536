find_package(GTest REQUIRED)
include(GoogleTest)

# Tests read real data from the read-only shared folder beside the checkout.
get_filename_component(MLEI_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

set(MLEI_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# mlei_add_test(NAME SOURCES ... LIBS ... [LABELS ...] [LOCK resource])
# LOCK: the tests of NAME never run at the same time (they share files they build, e.g. maps).
function(mlei_add_test name)
  cmake_parse_arguments(T "" "LOCK" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main mlei_warnings)
  target_include_directories(${name} PRIVATE ${MLEI_TESTS_DIR})  # run_mlei.hpp
  target_compile_definitions(${name} PRIVATE MLEI_SHARED_DIR="${MLEI_SHARED_DIR}"
                                             MLEI_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(props TIMEOUT 600)
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  if(T_LOCK)
    list(APPEND props RESOURCE_LOCK "${T_LOCK}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES ${props})
endfunction()

file(GLOB layer_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${layer_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
