mlei_add_test(test_session SOURCES test_session.cpp LIBS mlei_session)
# The kill-and-resume test runs the mlei binary.
add_dependencies(test_session mlei_cli)
