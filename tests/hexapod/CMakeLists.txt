if(MLEI_WITH_HEXAPOD)
  mlei_add_test(test_hexapod_controller SOURCES test_controller.cpp LIBS mlei_hexapod)
  mlei_add_test(test_hexapod_model SOURCES test_model.cpp LIBS mlei_hexapod)
  mlei_add_test(test_hexapod_episode SOURCES test_episode.cpp LIBS mlei_hexapod)
  mlei_add_test(test_hexapod_reality SOURCES test_reality.cpp LIBS mlei_hexapod)
  target_compile_definitions(test_hexapod_reality PRIVATE MLEI_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  # The presets' pinned episodes hold for the fixed instruction set without sanitizers, as the
  # arm's pinned trace (tests/experiments/CMakeLists.txt).
  if(MLEI_ARCH STREQUAL "x86-64-v3" AND NOT MLEI_SANITIZE)
    target_compile_definitions(test_hexapod_reality PRIVATE MLEI_PINNED_ARITHMETIC)
  endif()
  mlei_add_test(test_hexapod_repertoire SOURCES test_repertoire.cpp LIBS mlei_hexapod)
  if(TARGET mlei_cli)
    # Runs the `mlei` executable, so it needs it built first.
    mlei_add_test(test_hexapod_reality_cli SOURCES test_reality_cli.cpp LIBS mlei_hexapod)
    add_dependencies(test_hexapod_reality_cli mlei_cli)
  endif()
  # Replays 100 gaits of the Nature 2015 map; too slow for the sanitizer build.
  mlei_add_test(test_hexapod_archive SOURCES test_archive.cpp LIBS mlei_hexapod mlei_experiments LABELS no-sanitize)
  # Mesa's software OpenGL keeps allocations LeakSanitizer reports; it runs in the release build.
  mlei_add_test(test_hexapod_render SOURCES test_render.cpp LIBS mlei_hexapod gif LABELS no-sanitize)
endif()
