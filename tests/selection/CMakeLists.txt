mlei_add_test(test_selection SOURCES test_strategies.cpp test_new_rule.cpp LIBS mlei)
