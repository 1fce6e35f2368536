mlei_add_test(test_arm SOURCES test_arm.cpp LIBS mlei_tasks)
