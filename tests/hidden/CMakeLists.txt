# Tests that hide an effect in synthetic data and require `bucketdem diagnose` to find it, on
# real simulations (docs/analysis.md, "Tests that hide an effect"). hidden.baseline makes the
# six baseline replicates once (fixture); the diagnoses share one directory of re-simulations
# (RESOURCE_LOCK: one at a time). Two scenes, one source (hidden_effect_test.cpp):
# - label `hidden`: scenes/small-dig.yaml (170 grains of 30-60 mm). One record's pile-to-pile
#   scatter swamps most hidden effects, so of the single-record tests only the null case and
#   an offset alone (no time lag may be named beside it) run in CI; rate_null (twenty null
#   records on new piles, at most one may name an effect) is long. The series_* tests diagnose
#   ten records of ten piles together against ten baselines (a load-cell gain; a bucket
#   friction, alone and with an offset). The null and the gain run in CI; the friction's two
#   are long: they fail, the friction's scatter measured on piles that taught no response is
#   larger than the effect (docs/analysis.md, "Tests that hide an effect"). series_paper_case is the paper's case on scenes/small-dig-through.yaml: ten records of
#   a hidden finer gravel against twenty baselines, about an hour (label long). campaign_physical
#   is a campaign of three series (the small dig, through the pile, on a taller pile), long; it
#   fails on these scenes (docs/analysis.md, "On real simulations").
# - label `hidden_fine`: scenes/small-dig-fine.yaml (about 620 grains of 20-40 mm), each run
#   about six times the cost (about 20 min for all but the paper's case).
# Tests not in CI carry `long` too. The CI set costs about 8 min of one core, baselines included.
# in_ci: the test names (baseline, null, ...) of this scene that run in CI; with_series: also
# the series_* tests (ten records against ten baselines)
find_package(nlohmann_json 3 REQUIRED)
function(add_hidden_tests prefix scene label in_ci with_series)
  set(target ${prefix}_effect_tests)
  add_executable(${target} hidden_effect_test.cpp)
  target_link_libraries(${target} PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json bucketdem_warnings)
  target_compile_definitions(${target} PRIVATE BUCKETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BUCKETDEM_BINARY="$<TARGET_FILE:bucketdem>" HIDDEN_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/${prefix}-work"
    HIDDEN_SCENE="${scene}")
  add_dependencies(${target} bucketdem)

  set(env OMP_WAIT_POLICY=PASSIVE)
  foreach(name IN ITEMS baseline null rate_null offset_alone instrumental physical pair gain_and_offset
                        series_baseline series_null series_instrumental series_physical series_pair)
    if(name IN_LIST in_ci)
      set(labels_${name} "${label}")
    else()
      set(labels_${name} "${label};long")
    endif()
  endforeach()
  add_test(NAME ${prefix}.baseline COMMAND ${target} --gtest_filter=HiddenEffect.BaselineReplicates)
  set_tests_properties(${prefix}.baseline PROPERTIES FIXTURES_SETUP ${prefix}_baseline LABELS "${labels_baseline}"
    ENVIRONMENT "${env}" TIMEOUT 3600)
  foreach(name IN ITEMS null rate_null offset_alone instrumental physical pair gain_and_offset)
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
  # a campaign of one record of each of three series (the floor, through the pile, a taller
  # pile), six baselines of each scene of its own, long
  add_test(NAME ${prefix}.campaign_physical COMMAND ${target} --gtest_filter=HiddenEffect.campaign_physical_*)
  set_tests_properties(${prefix}.campaign_physical PROPERTIES FIXTURES_REQUIRED ${prefix}_baseline
    RESOURCE_LOCK ${prefix}_runs LABELS "${label};long" ENVIRONMENT "${env}" TIMEOUT 7200)
  foreach(name IN ITEMS series_null series_instrumental series_physical series_pair)
    add_test(NAME ${prefix}.${name} COMMAND ${target} --gtest_filter=HiddenEffect.${name}_*)
    set_tests_properties(${prefix}.${name} PROPERTIES FIXTURES_REQUIRED "${prefix}_baseline;${prefix}_series_baseline"
      RESOURCE_LOCK ${prefix}_runs LABELS "${labels_${name}}" ENVIRONMENT "${env}" TIMEOUT 3600)
  endforeach()
endfunction()

add_hidden_tests(hidden small-dig.yaml hidden "baseline;null;offset_alone;series_baseline;series_null;series_instrumental" ON)
# no series on the fine scene: it would cost about six times as much
add_hidden_tests(hidden_fine small-dig-fine.yaml hidden_fine "" OFF)
