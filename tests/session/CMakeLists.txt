mlei_add_test(test_session SOURCES test_session.cpp test_request.cpp test_session_cli.cpp LIBS mlei_session)
# The kill-and-resume and protocol tests run the mlei binary.
add_dependencies(test_session mlei_cli)
