mlei_add_test(test_experiments SOURCES test_statistics.cpp test_arm_experiment.cpp LIBS mlei_experiments)
# The CLI tests run the mlei binary.
add_dependencies(test_experiments mlei_cli)
if(MLEI_WITH_HEXAPOD)
  mlei_add_test(test_hexapod_adaptation SOURCES test_hexapod_adaptation.cpp LIBS mlei_experiments)
  add_dependencies(test_hexapod_adaptation mlei_cli)
endif()
