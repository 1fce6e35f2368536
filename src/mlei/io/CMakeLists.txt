# io layer: result files and map files; sources are added to mlei_qd.
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
target_sources(mlei_qd PRIVATE csv.cpp text_numbers.cpp map_binary.cpp map_text.cpp sferes_archive.cpp map_file.cpp
                               map_summary.cpp image.cpp bitmap_font.cpp map_plot.cpp)
target_link_libraries(mlei_qd PRIVATE ZLIB::ZLIB PNG::PNG)
