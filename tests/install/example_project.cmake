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

# The Python package as installed (docs/python.md): imported from the prefix's site-packages, from
# outside the source and build trees, it runs a short MLEI.
if(WITH_PYTHON)
  get_filename_component(site ${prefix}/${PYTHON_INSTALL_DIR} DIRECTORY)
  file(WRITE ${WORK_DIR}/use_mlei.py [=[
import numpy as np
import mlei
print(mlei.__file__)
opt = mlei.Optimizer([(0, 1)] * 2, [mlei.ZeroPrior(), lambda X: -X.sum(axis=1)], seed=1)
trace = opt.run(lambda x: -float(np.sum((x - 0.5) ** 2)), 6)
print("best", trace.best_reward.iloc[-1])
]=])
  run("import the installed Python package" ${CMAKE_COMMAND} -E chdir ${WORK_DIR} ${CMAKE_COMMAND} -E env
      PYTHONPATH=${site} ${PYTHON} ${WORK_DIR}/use_mlei.py)
  if(NOT last_output MATCHES "^${site}/mlei/__init__.py\nbest -?[0-9.e-]+")
    message(FATAL_ERROR "the installed Python package did not run from ${site}:\n${last_output}")
  endif()
endif()

# The README's example program, built as a user builds it.
run("configure examples/ask_tell" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/ask_tell -B ${WORK_DIR}/ask_tell
    -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
run("build examples/ask_tell" ${CMAKE_COMMAND} --build ${WORK_DIR}/ask_tell)
run("run examples/ask_tell" ${WORK_DIR}/ask_tell/ask_tell)
if(NOT last_output MATCHES "best reward")
  message(FATAL_ERROR "ask_tell printed no best reward:\n${last_output}")
endif()

# MLEI over maps read from files: the Sferes fixture, and the same map as a pyribs CSV.
set(fixture ${SOURCE_DIR}/../shared/fixtures/ite_nature2015_archive0.dat)
if(EXISTS ${fixture})
  run("configure examples/map_priors" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/map_priors
      -B ${WORK_DIR}/map_priors -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
  run("build examples/map_priors" ${CMAKE_COMMAND} --build ${WORK_DIR}/map_priors)
  run("convert the fixture to pyribs CSV" ${BUILD_DIR}/mlei map convert ${fixture} ${WORK_DIR}/nature.csv)
  run("run examples/map_priors" ${WORK_DIR}/map_priors/map_priors ${fixture} ${WORK_DIR}/nature.csv)
  if(NOT last_output MATCHES "best reward [0-9.]+ over 13161 cells of 2 maps")
    message(FATAL_ERROR "map_priors did not run MLEI over both maps:\n${last_output}")
  endif()
endif()
# Two fitness-first Sferes archives ("fitness d0 d1 genes", as Sferes2's CVT repertoires write),
# 2-D on the default 5-bin grid, one of whose maps is the robot.
if(EXISTS ${WORK_DIR}/map_priors/map_priors)
  set(left "")
  set(right "")
  set(at 0 0.25 0.5 0.75 1)  # the centres of the 5 round bins
  foreach(i RANGE 0 4)
    foreach(j RANGE 0 4)
      list(GET at ${i} x)
      list(GET at ${j} y)
      math(EXPR l "100 * (${i} + ${j})")
      math(EXPR r "100 * (8 - ${i} - ${j})")
      string(APPEND left "${l}.5 ${x} ${y} 0.5 0.25\n")
      string(APPEND right "${r}.5 ${x} ${y} 0.5 0.75\n")
    endforeach()
  endforeach()
  file(WRITE ${WORK_DIR}/left.dat "${left}")
  file(WRITE ${WORK_DIR}/right.dat "${right}")
  run("run examples/map_priors on fitness-first archives" ${WORK_DIR}/map_priors/map_priors --descriptor-dims 2
      ${WORK_DIR}/left.dat ${WORK_DIR}/right.dat)
  if(NOT last_output MATCHES "best reward [0-9.]+ over 25 cells of 2 maps")
    message(FATAL_ERROR "map_priors did not read the fitness-first archives:\n${last_output}")
  endif()
endif()

# Two pymap_elites CVT archives ("fitness centroid desc genome") over one centroids file, 6 of
# them, not on any grid; the maps disagree on which side is good.
if(EXISTS ${WORK_DIR}/map_priors/map_priors)
  set(centroids "0.1 0.2\n0.4 0.1\n0.8 0.3\n0.2 0.7\n0.6 0.6\n0.9 0.9\n")
  file(WRITE ${WORK_DIR}/centroids_6_2.dat "${centroids}")
  string(REPLACE "\n" ";" lines "${centroids}")
  set(west "")
  set(east "")
  set(k 0)
  foreach(c IN LISTS lines)
    if(c STREQUAL "")
      continue()
    endif()
    math(EXPR w "10 * (6 - ${k})")
    math(EXPR e "10 * ${k}")
    string(APPEND west "${w}.5 ${c} ${c} 0.5 0.25\n")
    string(APPEND east "${e}.5 ${c} ${c} 0.5 0.75\n")
    math(EXPR k "${k} + 1")
  endforeach()
  file(WRITE ${WORK_DIR}/archive_west.dat "${west}")
  file(WRITE ${WORK_DIR}/archive_east.dat "${east}")
  run("run examples/map_priors on pymap_elites CVT archives" ${WORK_DIR}/map_priors/map_priors --centroids
      ${WORK_DIR}/centroids_6_2.dat ${WORK_DIR}/archive_west.dat ${WORK_DIR}/archive_east.dat)
  if(NOT last_output MATCHES "best reward [0-9.]+ over 6 CVT cells of 2 maps")
    message(FATAL_ERROR "map_priors did not read the CVT archives:\n${last_output}")
  endif()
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
