mlei_add_test(test_bo SOURCES test_optimizer.cpp LIBS mlei)
