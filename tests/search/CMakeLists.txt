mlei_add_test(test_search SOURCES test_candidate_search.cpp test_box_search.cpp test_direct.cpp test_local_searches.cpp
              LIBS mlei)
