target_sources(mlei PRIVATE random.cpp box.cpp cell_layout.cpp parallel.cpp atomic_file.cpp progress.cpp interrupt.cpp csv.cpp option_table.cpp)
# A descriptor's CVT cell (its nearest centroid) is the same with every instruction set: no fused
# multiply-adds in the distances (qd/cvt.cpp, which makes the centroids, is built the same way).
set_source_files_properties(cell_layout.cpp TARGET_DIRECTORY mlei PROPERTIES
                            COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>")
