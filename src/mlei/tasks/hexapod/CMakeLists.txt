# mlei_hexapod: the MuJoCo hexapod (robot model, terrains, damages, controller, episodes,
# trajectory CSV, offscreen rendering).
find_package(mujoco REQUIRED)
find_library(MLEI_OSMESA_LIBRARY OSMesa REQUIRED)
find_library(MLEI_GIF_LIBRARY gif REQUIRED)

add_library(mlei_hexapod
  controller.cpp damage.cpp environment.cpp robot_model.cpp world.cpp scenario.cpp
  descriptors.cpp episode.cpp repertoire.cpp trajectory_csv.cpp render.cpp reality.cpp reality_factors.cpp
  reality_file.cpp)
add_library(mlei::hexapod ALIAS mlei_hexapod)
target_link_libraries(mlei_hexapod PUBLIC mlei mujoco::mujoco
                                   PRIVATE mlei_qd
                                           ${MLEI_OSMESA_LIBRARY} ${MLEI_GIF_LIBRARY} mlei_warnings)
