target_sources(mlei PRIVATE gap_prior.cpp optimizer.cpp options_json.cpp)
