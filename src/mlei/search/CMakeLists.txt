target_sources(mlei PRIVATE acquisition_spec.cpp candidate_search.cpp box_search.cpp)
