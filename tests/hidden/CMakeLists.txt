# Tests that hide an effect in synthetic data and require `bucketdem diagnose` to find it
# (issue 4), on real simulations of scenes/small-dig.yaml. hidden.baseline makes the six
# baseline replicates once (fixture); the diagnoses share one directory of re-simulations
# (RESOURCE_LOCK: one at a time). Labels `hidden` and `long`: left out of CI. On the small
# dig the pile-to-pile scatter (payload 2.7-4.2 kg across seeds, 170 grains) still swamps the
# hidden effects, so these fail today (docs/analysis.md, "Tests that hide an effect").
add_executable(hidden_effect_tests hidden_effect_test.cpp)
target_link_libraries(hidden_effect_tests PRIVATE GTest::gtest_main yaml-cpp bucketdem_warnings)
target_compile_definitions(hidden_effect_tests PRIVATE BUCKETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BUCKETDEM_BINARY="$<TARGET_FILE:bucketdem>" HIDDEN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(hidden_effect_tests bucketdem)

set(HIDDEN_ENV OMP_WAIT_POLICY=PASSIVE)
add_test(NAME hidden.baseline COMMAND hidden_effect_tests --gtest_filter=HiddenEffect.BaselineReplicates)
set_tests_properties(hidden.baseline PROPERTIES FIXTURES_SETUP hidden_baseline LABELS "hidden;long"
  ENVIRONMENT "${HIDDEN_ENV}" TIMEOUT 1200)
foreach(name IN ITEMS null instrumental physical pair)
  add_test(NAME hidden.${name} COMMAND hidden_effect_tests --gtest_filter=HiddenEffect.${name}_*)
  set_tests_properties(hidden.${name} PROPERTIES FIXTURES_REQUIRED hidden_baseline RESOURCE_LOCK hidden_runs
    LABELS "hidden;long" ENVIRONMENT "${HIDDEN_ENV}" TIMEOUT 1200)
endforeach()
add_test(NAME hidden.paper_case COMMAND hidden_effect_tests --gtest_filter=HiddenEffect.paper_case_*)
set_tests_properties(hidden.paper_case PROPERTIES FIXTURES_REQUIRED hidden_baseline RESOURCE_LOCK hidden_runs
  LABELS "hidden;long" ENVIRONMENT "${HIDDEN_ENV}" TIMEOUT 3600)
