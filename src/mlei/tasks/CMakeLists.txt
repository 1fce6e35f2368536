# tasks layer: the planar arm, the QD and BO test functions (mlei_tasks) and the MuJoCo hexapod (mlei_hexapod, in hexapod/).
target_sources(mlei_tasks PRIVATE arm.cpp arm_repertoire.cpp linear_projection.cpp test_functions.cpp)
if(MLEI_WITH_HEXAPOD)
  add_subdirectory(hexapod)
endif()
