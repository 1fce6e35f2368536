mlei_add_test(test_experiments SOURCES test_comparison.cpp test_replicates.cpp test_arm_experiment.cpp test_map_shrinkage.cpp
              LIBS mlei_experiments)
target_compile_definitions(test_experiments PRIVATE MLEI_ARCH_NAME="${MLEI_ARCH}")
# The pinned trace holds for the fixed instruction set only (CMakeLists.txt, MLEI_ARCH), and is
# checked in the optimised build without sanitizers, the one users run.
if(MLEI_ARCH STREQUAL "x86-64-v3" AND NOT MLEI_SANITIZE)
  target_compile_definitions(test_experiments PRIVATE MLEI_PINNED_ARITHMETIC)
endif()
# The CLI tests run the mlei binary.
add_dependencies(test_experiments mlei_cli)
if(MLEI_WITH_HEXAPOD)
  mlei_add_test(test_hexapod_adaptation SOURCES test_hexapod_adaptation.cpp test_experiment_options.cpp LIBS mlei_experiments)
  add_dependencies(test_hexapod_adaptation mlei_cli)
  # Its tests share the maps they build (test_reality_gap.cpp, shared_maps).
  mlei_add_test(test_reality_gap SOURCES test_reality_gap.cpp ${PROJECT_SOURCE_DIR}/apps/mlei/session_process.cpp
                LIBS mlei_experiments LOCK reality_gap_maps)
  target_include_directories(test_reality_gap PRIVATE ${PROJECT_SOURCE_DIR}/apps/mlei)
  add_dependencies(test_reality_gap mlei_cli)
endif()
