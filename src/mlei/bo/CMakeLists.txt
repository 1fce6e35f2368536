target_sources(mlei PRIVATE optimizer.cpp)
