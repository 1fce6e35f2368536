# qd layer: MAP-Elites; sources are added to mlei_qd.
target_sources(mlei_qd PRIVATE grid_archive.cpp variation.cpp map_elites.cpp local_evaluation.cpp checkpoint.cpp
                               run.cpp)

# mlei_qd_mpi: MAP-Elites batches evaluated over MPI ranks (rank 0 owns the archive).
if(MLEI_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  add_library(mlei_qd_mpi mpi_farm.cpp)
  add_library(mlei::qd_mpi ALIAS mlei_qd_mpi)
  target_link_libraries(mlei_qd_mpi PUBLIC mlei_qd PRIVATE MPI::MPI_C mlei_warnings)
  # The C API from C++: keep OpenMPI's and MPICH's deprecated C++ bindings out.
  target_compile_definitions(mlei_qd_mpi PRIVATE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
endif()
