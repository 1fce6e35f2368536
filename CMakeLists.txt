cmake_minimum_required(VERSION 3.22)
project(mlei VERSION 0.9.0 LANGUAGES C CXX)

# Options --------------------------------------------------------------------
option(MLEI_BUILD_TESTS "Build the test suite" ON)
option(MLEI_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MLEI_BUILD_APPS "Build the mlei command line" ON)
option(MLEI_WITH_HEXAPOD "Build the MuJoCo hexapod simulator" ON)
option(MLEI_WITH_MPI "Build distributed MAP-Elites over MPI" ON)
option(MLEI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# The Python package (`import mlei`, python/mlei): AUTO builds it where pybind11-dev and python3-dev
# are installed (and not under the sanitizers, whose runtime Python does not load); ON requires them.
set(MLEI_PYTHON AUTO CACHE STRING "Build the Python package: AUTO, ON or OFF")
set_property(CACHE MLEI_PYTHON PROPERTY STRINGS AUTO ON OFF)
# The instruction set (-march). Every BO decision depends on the arithmetic (vector width, fused
# multiply-adds), so the default is a fixed level: the same binaries give the same results, bit
# for bit, on every CPU that runs them (on x86-64: x86-64-v3, AVX2 + FMA, the CPUs of 2015 on).
# "native" tunes for the build machine (about 1.2x faster MLEI steps on AVX-512 CPUs, but results
# that depend on the CPU); an empty value leaves the compiler's default.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(MLEI_DEFAULT_ARCH x86-64-v3)
else()
  set(MLEI_DEFAULT_ARCH "")
endif()
set(MLEI_ARCH "${MLEI_DEFAULT_ARCH}" CACHE STRING
    "Instruction set passed as -march= (x86-64-v3 by default on x86-64; native; empty: the compiler's default)")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

add_library(mlei_warnings INTERFACE)
target_compile_options(mlei_warnings INTERFACE -Wall -Wextra -Wpedantic
  # GCC 12 reports false 'maybe-uninitialized' warnings inside its own vector intrinsics when
  # Eigen is inlined with -march=native or x86-64-v3 (a known GCC bug, not in our code).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>
  # GCC 12 also reports false 'restrict' overlaps in std::string concatenation (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
# The CPU flags are part of mlei's interface: Eigen's object layout (alignment) depends on them,
# so code that links mlei must be compiled with the same ones or it crashes.
add_library(mlei_arch INTERFACE)
if(MLEI_ARCH)
  target_compile_options(mlei_arch INTERFACE -march=${MLEI_ARCH})
endif()
if(MLEI_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies (all from Debian's packages, see scripts/setup.sh) -------------
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(TBB REQUIRED)
find_package(Threads REQUIRED)
find_library(CERF_LIBRARY cerf REQUIRED)

# The Python package links the static libraries into a shared module: they must then be
# position-independent code (no effect on the arithmetic).
set(MLEI_BUILD_PYTHON OFF)
if(MLEI_PYTHON AND NOT MLEI_SANITIZE)
  # Debian's interpreter first: python3-numpy and python3-pandas are installed for it.
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  if(MLEI_PYTHON STREQUAL "ON")
    find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
    find_package(pybind11 2.10 CONFIG REQUIRED)
  else()
    find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
    find_package(pybind11 2.10 CONFIG QUIET)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    set(MLEI_BUILD_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "mlei: no Python package (install pybind11-dev and python3-dev, or set MLEI_PYTHON=OFF)")
  endif()
endif()

include(GNUInstallDirs)

# Libraries ------------------------------------------------------------------
# mlei: the Bayesian-optimisation engine (core, gp, prior, acquisition, search, bo).
add_library(mlei)
add_library(mlei::mlei ALIAS mlei)
target_include_directories(mlei PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mlei PUBLIC mlei_arch Eigen3::Eigen TBB::tbb Threads::Threads
                           PRIVATE NLopt::nlopt ${CERF_LIBRARY} mlei_warnings)
target_compile_features(mlei PUBLIC cxx_std_20)

# mlei_qd: MAP-Elites and the map files (qd, io).
add_library(mlei_qd)
add_library(mlei::qd ALIAS mlei_qd)
target_link_libraries(mlei_qd PUBLIC mlei PRIVATE mlei_warnings)

# mlei_tasks: the planar arm (and, in mlei_hexapod, the MuJoCo hexapod).
add_library(mlei_tasks)
add_library(mlei::tasks ALIAS mlei_tasks)
target_link_libraries(mlei_tasks PUBLIC mlei PRIVATE mlei_warnings)

# mlei_experiments: the paper's protocols, statistics and reports.
add_library(mlei_experiments)
add_library(mlei::experiments ALIAS mlei_experiments)
target_link_libraries(mlei_experiments PUBLIC mlei mlei_tasks mlei_qd mlei_session PRIVATE mlei_warnings)

# mlei_session: a crash-safe BO session over JSON lines, for a robot in any language (`mlei session`).
add_library(mlei_session)
add_library(mlei::session ALIAS mlei_session)
target_link_libraries(mlei_session PUBLIC mlei_qd PRIVATE mlei_warnings)

add_subdirectory(src/mlei)
if(MLEI_WITH_HEXAPOD)
  target_link_libraries(mlei_experiments PUBLIC mlei_hexapod)
endif()

if(MLEI_BUILD_APPS)
  add_subdirectory(apps/mlei)
endif()
if(MLEI_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(MLEI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MLEI_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# Installation: find_package(mlei [COMPONENTS hexapod experiments mpi]) --------
# The installed targets have the names of the in-tree aliases (mlei::mlei, mlei::qd, ...). The
# core (mlei, qd, tasks, session) needs only Eigen, NLopt, TBB and zlib; the components that need MuJoCo
# or MPI have export sets of their own, loaded only when asked for (cmake/mleiConfig.cmake.in).
set_target_properties(mlei_qd PROPERTIES EXPORT_NAME qd)
set_target_properties(mlei_tasks PROPERTIES EXPORT_NAME tasks)
set_target_properties(mlei_experiments PROPERTIES EXPORT_NAME experiments)
set_target_properties(mlei_session PROPERTIES EXPORT_NAME session)
install(TARGETS mlei mlei_qd mlei_tasks mlei_session mlei_warnings mlei_arch EXPORT mleiTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT mleiTargets NAMESPACE mlei:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mlei)
set(MLEI_COMPONENTS experiments)
install(TARGETS mlei_experiments EXPORT mleiExperimentsTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT mleiExperimentsTargets NAMESPACE mlei:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mlei)
if(MLEI_WITH_HEXAPOD)
  list(APPEND MLEI_COMPONENTS hexapod)
  set_target_properties(mlei_hexapod PROPERTIES EXPORT_NAME hexapod)
  install(TARGETS mlei_hexapod EXPORT mleiHexapodTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT mleiHexapodTargets NAMESPACE mlei:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mlei)
endif()
if(MLEI_WITH_MPI)
  list(APPEND MLEI_COMPONENTS mpi)
  set_target_properties(mlei_qd_mpi PROPERTIES EXPORT_NAME qd_mpi)
  install(TARGETS mlei_qd_mpi EXPORT mleiMpiTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(EXPORT mleiMpiTargets NAMESPACE mlei:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mlei)
endif()
install(DIRECTORY src/mlei DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/mleiConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/mleiConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mlei)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/mleiConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/mleiConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/mleiConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mlei)
