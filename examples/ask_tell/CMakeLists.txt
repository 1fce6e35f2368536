# A user project driving the mlei optimiser: build with
#   cmake -S examples/ask_tell -B build/example -DCMAKE_PREFIX_PATH=<mlei install prefix>
cmake_minimum_required(VERSION 3.22)
project(mlei_ask_tell_example CXX)
find_package(mlei REQUIRED)
add_executable(ask_tell main.cpp)
target_link_libraries(ask_tell PRIVATE mlei::mlei)
