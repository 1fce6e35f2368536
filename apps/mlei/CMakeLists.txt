# The `mlei` command line: one file per subcommand, registered in main.cpp.
add_executable(mlei_cli main.cpp)
set_target_properties(mlei_cli PROPERTIES OUTPUT_NAME mlei RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(mlei_cli PRIVATE mlei_experiments mlei_warnings)
target_compile_definitions(mlei_cli PRIVATE MLEI_VERSION="${PROJECT_VERSION}"
                                            MLEI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS mlei_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
