mlei_add_test(test_qd SOURCES test_archive.cpp test_variation.cpp test_map_elites.cpp LIBS mlei_qd mlei_tasks)

# MPI: rank 0 owns the archive, two workers evaluate; the archive must equal the single-process one.
if(TARGET mlei_qd_mpi)
  add_executable(test_qd_mpi mpi_equivalence.cpp)
  target_link_libraries(test_qd_mpi PRIVATE mlei_qd_mpi mlei_tasks mlei_warnings)
  add_test(NAME qd.mpi_equals_single_process
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 3 $<TARGET_FILE:test_qd_mpi>)
  # OpenMPI refuses to run as root (CI containers) unless told it is intended.
  set_tests_properties(qd.mpi_equals_single_process PROPERTIES LABELS no-sanitize TIMEOUT 120
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endif()
