target_sources(mlei PRIVATE statistics.cpp)
