# qd layer: MAP-Elites; sources are added to mlei_qd.
find_package(ZLIB REQUIRED)
# Boost.Random (header-only): the emitters' ziggurat normal numbers (normal_draws.hpp).
find_package(Boost 1.74 REQUIRED)
target_sources(mlei_qd PRIVATE grid_archive.cpp archive_codec.cpp variation.cpp emitter.cpp mutation_emitter.cpp
                               iso_line_emitter.cpp cma_es.cpp cma_emitter.cpp map_elites.cpp local_evaluation.cpp
                               checkpoint.cpp run.cpp map_priors.cpp cvt.cpp map_elites_options.cpp)
target_link_libraries(mlei_qd PRIVATE ZLIB::ZLIB Boost::headers)
# CVT centroids are the same bits for a seed with every instruction set (MLEI_ARCH, native, other
# CPUs): no fused multiply-adds, which GCC and Clang otherwise make of a * b + c where FMA exists.
set_source_files_properties(cvt.cpp TARGET_DIRECTORY mlei_qd PROPERTIES
                            COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>")

# mlei_qd_mpi: MAP-Elites batches evaluated over MPI ranks (rank 0 owns the archive).
if(MLEI_WITH_MPI)
  # The C API called from C++, found through FindMPI's CXX component: an installed mlei_qd_mpi
  # then needs only the CXX language in the user's project (the C component needs C enabled).
  # MPI_CXX_SKIP_MPICXX keeps the deprecated C++ bindings out.
  set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "Skip the MPI C++ bindings")
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(mlei_qd_mpi mpi_farm.cpp)
  add_library(mlei::qd_mpi ALIAS mlei_qd_mpi)
  target_link_libraries(mlei_qd_mpi PUBLIC mlei_qd PRIVATE MPI::MPI_CXX mlei_warnings)
  target_compile_definitions(mlei_qd_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
