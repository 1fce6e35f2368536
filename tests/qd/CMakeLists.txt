mlei_add_test(test_qd SOURCES test_archive.cpp test_variation.cpp test_map_elites.cpp LIBS mlei_qd mlei_tasks)
