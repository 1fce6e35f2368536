mlei_add_test(test_arm SOURCES test_arm.cpp LIBS mlei_tasks)
mlei_add_test(test_linear_projection SOURCES test_linear_projection.cpp LIBS mlei_tasks)
mlei_add_test(test_test_functions SOURCES test_test_functions.cpp LIBS mlei_tasks)
