# Tests that hide an effect in synthetic data and require `bucketdem diagnose` to find it
# (issue 4), on real simulations. hidden.baseline makes the six baseline replicates once
# (fixture); the diagnoses share one directory of re-simulations (RESOURCE_LOCK: one at a
# time). Two scenes, one source (tests/hidden/hidden_effect_test.cpp):
# - label `hidden`: scenes/small-dig.yaml (170 grains of 30-60 mm). There the pile-to-pile
#   scatter (payload 2.7-4.2 kg across seeds) swamps the hidden effects in one record, and the
#   single-record tests but the null case fail (docs/analysis.md, "Tests that hide an effect").
#   The series_* tests (since session 15) diagnose ten records of ten piles together against
#   ten baselines, where a bucket friction of 12-16 deg is found, alone and with an offset,
#   and a load-cell gain (session 16: once the records' own scatter counts, a lag no longer
#   ties with it; docs/analysis.md, "A series of records"). series_paper_case (long, since
#   session 17) is the paper's case on its own scene, scenes/small-dig-through.yaml: ten records
#   of a hidden finer gravel against twenty baselines of that scene, about an hour (passes).
# - label `hidden_fine`: scenes/small-dig-fine.yaml (about 620 grains of 20-40 mm), each run
#   about six times the cost (about 20 min for all but the paper's case). Session 12: the null
#   and the instrumental cases pass; the friction of the physical and pair cases is not
#   distinguishable from 35 deg on one record of this dig (29.1 +- 3.4 deg for 21.8), so those
#   fail (docs/analysis.md, "Session 12").
# Both also carry `long` (left out of CI), except the small dig's null case and its series,
# which pass: about 8 min of one core, the baselines included.
# in_ci: the test names (baseline, null, ...) of this scene that run in CI; with_series: also
# the series_* tests (ten records against ten baselines)
function(add_hidden_tests prefix scene label in_ci with_series)
  set(target ${prefix}_effect_tests)
  add_executable(${target} hidden_effect_test.cpp)
  target_link_libraries(${target} PRIVATE GTest::gtest_main yaml-cpp bucketdem_warnings)
  target_compile_definitions(${target} PRIVATE BUCKETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BUCKETDEM_BINARY="$<TARGET_FILE:bucketdem>" HIDDEN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/${prefix}-work"
    HIDDEN_SCENE="${scene}")
  add_dependencies(${target} bucketdem)

  set(env OMP_WAIT_POLICY=PASSIVE)
  foreach(name IN ITEMS baseline null instrumental physical pair gain_and_offset series_baseline series_null
                        series_instrumental series_physical series_pair)
    if(name IN_LIST in_ci)
      set(labels_${name} "${label}")
    else()
      set(labels_${name} "${label};long")
    endif()
  endforeach()
  add_test(NAME ${prefix}.baseline COMMAND ${target} --gtest_filter=HiddenEffect.BaselineReplicates)
  set_tests_properties(${prefix}.baseline PROPERTIES FIXTURES_SETUP ${prefix}_baseline LABELS "${labels_baseline}"
    ENVIRONMENT "${env}" TIMEOUT 3600)
  foreach(name IN ITEMS null instrumental physical pair gain_and_offset)
    add_test(NAME ${prefix}.${name} COMMAND ${target} --gtest_filter=HiddenEffect.${name}_*)
    set_tests_properties(${prefix}.${name} PROPERTIES FIXTURES_REQUIRED ${prefix}_baseline
      RESOURCE_LOCK ${prefix}_runs LABELS "${labels_${name}}" ENVIRONMENT "${env}" TIMEOUT 3600)
  endforeach()
  add_test(NAME ${prefix}.paper_case COMMAND ${target} --gtest_filter=HiddenEffect.paper_case_*)
  set_tests_properties(${prefix}.paper_case PROPERTIES FIXTURES_REQUIRED ${prefix}_baseline
    RESOURCE_LOCK ${prefix}_runs LABELS "${label};long" ENVIRONMENT "${env}" TIMEOUT 7200)
  if(NOT with_series)
    return()
  endif()
  # the series (ten records against ten baselines): seeds 7-10 on top of the six
  add_test(NAME ${prefix}.series_baseline COMMAND ${target} --gtest_filter=HiddenEffect.SeriesBaselineReplicates)
  set_tests_properties(${prefix}.series_baseline PROPERTIES FIXTURES_SETUP ${prefix}_series_baseline
    FIXTURES_REQUIRED ${prefix}_baseline LABELS "${labels_series_baseline}" ENVIRONMENT "${env}" TIMEOUT 3600)
  # the paper's case on its own scene (small-dig-through: twenty baselines of its own), long
  add_test(NAME ${prefix}.series_paper_case COMMAND ${target} --gtest_filter=HiddenEffect.series_paper_case_*)
  set_tests_properties(${prefix}.series_paper_case PROPERTIES RESOURCE_LOCK ${prefix}_runs LABELS "${label};long"
    ENVIRONMENT "${env}" TIMEOUT 7200)
  foreach(name IN ITEMS series_null series_instrumental series_physical series_pair)
    add_test(NAME ${prefix}.${name} COMMAND ${target} --gtest_filter=HiddenEffect.${name}_*)
    set_tests_properties(${prefix}.${name} PROPERTIES FIXTURES_REQUIRED "${prefix}_baseline;${prefix}_series_baseline"
      RESOURCE_LOCK ${prefix}_runs LABELS "${labels_${name}}" ENVIRONMENT "${env}" TIMEOUT 3600)
  endforeach()
endfunction()

add_hidden_tests(hidden small-dig.yaml hidden "baseline;null;series_baseline;series_null;series_instrumental;series_physical;series_pair" ON)
# the fine scene's series would cost about six times as much and has not been run
add_hidden_tests(hidden_fine small-dig-fine.yaml hidden_fine "" OFF)
