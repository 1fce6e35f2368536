target_sources(mlei PRIVATE optimizer.cpp options_json.cpp)
