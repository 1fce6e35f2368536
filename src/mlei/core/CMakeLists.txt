target_sources(mlei PRIVATE random.cpp box.cpp grid.cpp parallel.cpp atomic_file.cpp progress.cpp interrupt.cpp csv.cpp)
