find_package(ZLIB REQUIRED)
mlei_add_test(test_io_maps SOURCES test_map_binary.cpp test_sferes_archive.cpp test_map_text.cpp test_map_file.cpp
              test_map_summary.cpp test_pyribs_csv.cpp test_cvt_maps.cpp LIBS mlei_qd ZLIB::ZLIB)
if(TARGET mlei_cli)
  # Runs the `mlei` executable, so it needs it built first.
  mlei_add_test(test_io_map_cli SOURCES test_map_cli.cpp LIBS mlei_qd)
  add_dependencies(test_io_map_cli mlei_cli)
endif()
