# qd layer: MAP-Elites; sources are added to mlei_qd.
target_sources(mlei_qd PRIVATE grid_archive.cpp variation.cpp map_elites.cpp local_evaluation.cpp checkpoint.cpp
                               run.cpp)
