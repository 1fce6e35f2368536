target_sources(mlei PRIVATE random.cpp box.cpp parallel.cpp atomic_file.cpp progress.cpp)
