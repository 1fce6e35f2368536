# experiments layer: sources are added to mlei_experiments.
target_sources(mlei_experiments PRIVATE protocol.cpp replicates.cpp comparison.cpp map_shrinkage.cpp)
target_sources(mlei_experiments PRIVATE arm_experiment.cpp arm_options.cpp arm_report.cpp)
if(MLEI_WITH_HEXAPOD)
  target_sources(mlei_experiments PRIVATE hexapod_priors.cpp hexapod_adaptation.cpp adaptation_options.cpp hexapod_report.cpp
                                           reality_gap.cpp reality_gap_options.cpp simulated_predictions.cpp)
endif()
