# io layer: map files; sources are added to mlei_qd.
target_sources(mlei_qd PRIVATE text_numbers.cpp map_text.cpp sferes_archive.cpp map_file.cpp map_summary.cpp archive_import.cpp pyribs_csv.cpp)
