# experiments layer: sources are added to mlei_experiments.
target_sources(mlei_experiments PRIVATE statistics.cpp arm_experiment.cpp arm_report.cpp)
