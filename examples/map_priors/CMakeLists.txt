# MLEI over maps of one's own, as a user project: build with
#   cmake -S examples/map_priors -B build/map_priors -DCMAKE_PREFIX_PATH=<mlei install prefix>
# It needs the core only (no MuJoCo, no MPI).
cmake_minimum_required(VERSION 3.22)
project(mlei_map_priors_example CXX)
find_package(mlei REQUIRED)
add_executable(map_priors main.cpp)
target_link_libraries(map_priors PRIVATE mlei::qd)
