# io layer: map files and their pictures; sources are added to mlei_qd.
find_package(PNG REQUIRED)
target_sources(mlei_qd PRIVATE text_numbers.cpp map_text.cpp sferes_archive.cpp map_file.cpp map_summary.cpp image.cpp
                               bitmap_font.cpp map_plot.cpp)
target_link_libraries(mlei_qd PRIVATE PNG::PNG)
