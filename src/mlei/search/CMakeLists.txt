target_sources(mlei PRIVATE candidate_search.cpp box_search.cpp prior_model.cpp)
