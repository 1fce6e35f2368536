target_sources(mlei PRIVATE expected_improvement.cpp prior_selection.cpp)
