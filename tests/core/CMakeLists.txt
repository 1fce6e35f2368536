mlei_add_test(test_core SOURCES test_random.cpp test_box.cpp test_atomic_file.cpp test_progress.cpp test_parallel.cpp test_enum_names.cpp test_option_table.cpp LIBS mlei)
