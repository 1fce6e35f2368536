target_sources(mlei PRIVATE acquisition.cpp expected_improvement.cpp prior_selection.cpp)
