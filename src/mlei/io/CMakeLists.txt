# io layer: result files and map files; sources are added to mlei_qd.
target_sources(mlei_qd PRIVATE csv.cpp)
