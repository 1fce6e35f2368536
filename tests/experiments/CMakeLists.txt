mlei_add_test(test_experiments SOURCES test_statistics.cpp test_arm_experiment.cpp LIBS mlei_experiments)
# The CLI tests run the mlei binary.
add_dependencies(test_experiments mlei_cli)
