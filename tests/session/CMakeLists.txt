# The pipe client of `mlei session` processes is the command line's (apps/mlei/session_process.cpp).
mlei_add_test(test_session SOURCES test_session.cpp test_request.cpp test_session_cli.cpp
                                   ${PROJECT_SOURCE_DIR}/apps/mlei/session_process.cpp LIBS mlei_session)
target_include_directories(test_session PRIVATE ${PROJECT_SOURCE_DIR}/apps/mlei)
# The kill-and-resume and protocol tests run the mlei binary.
add_dependencies(test_session mlei_cli)
