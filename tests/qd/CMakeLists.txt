mlei_add_test(test_qd SOURCES test_archive.cpp test_variation.cpp test_map_elites.cpp test_map_priors.cpp
                      test_cvt.cpp test_emitters.cpp test_map_elites_options.cpp LIBS mlei_qd mlei_tasks)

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

mlei_add_test(test_qd_checkpoint SOURCES test_checkpoint.cpp LIBS mlei_qd mlei_tasks)
# Kills the `mlei` binary with SIGKILL and resumes it.
if(TARGET mlei_cli)
  mlei_add_test(test_qd_resume SOURCES test_resume_after_kill.cpp LIBS mlei_qd)
  add_dependencies(test_qd_resume mlei_cli)
endif()

# The same through the command line: `mpirun -np 3 mlei map-elites --mpi` writes the map file
# of the single-process run, byte for byte.
if(TARGET mlei_qd_mpi AND TARGET mlei_cli)
  set(me_args "map-elites --task arm --arm-bins 30 --evaluations 6000 --batch 150 --seed 21 --quiet")
  add_test(NAME qd.mpi_cli_equals_single_process
           COMMAND sh -c "\"$0\" --oversubscribe -np 3 \"$1\" ${me_args} --mpi --out mpi_cli.bin >/dev/null \
&& \"$1\" ${me_args} --threads 2 --out local_cli.bin >/dev/null && cmp mpi_cli.bin local_cli.bin"
                   ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:mlei_cli>)
  set_tests_properties(qd.mpi_cli_equals_single_process PROPERTIES LABELS no-sanitize TIMEOUT 120
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
if(TARGET mlei_cli)
  mlei_add_test(test_qd_cli SOURCES test_map_elites_cli.cpp LIBS mlei_qd)
  add_dependencies(test_qd_cli mlei_cli)
endif()
if(TARGET mlei_cli AND TARGET mlei_hexapod)
  mlei_add_test(test_qd_hexapod SOURCES test_map_elites_hexapod.cpp LIBS mlei_qd)
  add_dependencies(test_qd_hexapod mlei_cli)
endif()
