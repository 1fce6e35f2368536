target_sources(mlei PRIVATE candidate_search.cpp box_search.cpp direct.cpp local_searches.cpp prior_model.cpp)
# DIRECT-L rounds as NLopt's build does (no fused multiply-adds), so that it evaluates NLopt's very
# points (search/direct.hpp).
set_source_files_properties(direct.cpp TARGET_DIRECTORY mlei PROPERTIES
                            COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-ffp-contract=off>")
