mlei_add_test(test_stats SOURCES test_statistics.cpp LIBS mlei)
