# cmake -P script run by the install.example_project test (tests/install/CMakeLists.txt).
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# The README's example program, built as a user builds it.
run("configure examples/ask_tell" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/ask_tell -B ${WORK_DIR}/ask_tell
    -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
run("build examples/ask_tell" ${CMAKE_COMMAND} --build ${WORK_DIR}/ask_tell)
run("run examples/ask_tell" ${WORK_DIR}/ask_tell/ask_tell)
if(NOT last_output MATCHES "best reward")
  message(FATAL_ERROR "ask_tell printed no best reward:\n${last_output}")
endif()

# Components: each loads its targets, and the core loads none of theirs.
function(check_components name components expected absent)
  run("find_package(mlei COMPONENTS ${components})" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/install/components
      -B ${WORK_DIR}/components_${name} -G ${GENERATOR} -DCMAKE_PREFIX_PATH=${prefix}
      "-DMLEI_WANT=${components}" "-DMLEI_EXPECT=${expected}" "-DMLEI_ABSENT=${absent}")
endfunction()
set(core "mlei::mlei;mlei::qd;mlei::tasks")
check_components(core "" "${core}" "mlei::hexapod;mlei::experiments;mlei::qd_mpi")
if(WITH_HEXAPOD)
  check_components(hexapod "hexapod" "${core};mlei::hexapod" "mlei::experiments;mlei::qd_mpi")
  check_components(experiments "experiments" "${core};mlei::hexapod;mlei::experiments" "mlei::qd_mpi")
else()
  check_components(experiments "experiments" "${core};mlei::experiments" "mlei::qd_mpi")
endif()
if(WITH_MPI)
  check_components(mpi "mpi" "${core};mlei::qd_mpi" "mlei::hexapod;mlei::experiments")
endif()
