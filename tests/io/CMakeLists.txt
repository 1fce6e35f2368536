find_package(ZLIB REQUIRED)
mlei_add_test(test_io_maps SOURCES test_map_binary.cpp test_sferes_archive.cpp test_map_text.cpp test_map_file.cpp LIBS mlei_qd ZLIB::ZLIB)
