# The run pipeline on a reduced scene: a pile is made once (fixture), the dig and the
# kill-and-resume test use it from the cache in the build tree.
add_executable(run_tests run_pipeline_test.cpp level_bed_test.cpp gate_lift_test.cpp)
target_link_libraries(run_tests PRIVATE bucketdem_app GTest::gtest_main bucketdem_warnings)
target_compile_definitions(run_tests PRIVATE BUCKETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  BUCKETDEM_RUN_TEST_DIR="${CMAKE_CURRENT_BINARY_DIR}/work")
add_dependencies(run_tests bucketdem)
# the frames a video decodes to, for the shell tests (resume_exact.sh)
add_executable(video_frames video_frames.cpp)
target_link_libraries(video_frames PRIVATE bucketdem_render bucketdem_warnings)

set(RUN_TEST_ENV OMP_WAIT_POLICY=PASSIVE)
add_test(NAME run.reduced_pile COMMAND run_tests --gtest_filter=RunPipeline.ReducedPile*)
set_tests_properties(run.reduced_pile PROPERTIES FIXTURES_SETUP reduced_pile LABELS run ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 1200)
add_test(NAME run.reduced_dig COMMAND run_tests --gtest_filter=RunPipeline.ReducedDig*)
set_tests_properties(run.reduced_dig PROPERTIES FIXTURES_REQUIRED reduced_pile FIXTURES_SETUP reduced_dig
  LABELS run ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 1200)
add_test(NAME run.kill_and_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_and_resume.sh $<TARGET_FILE:bucketdem>
          ${CMAKE_CURRENT_SOURCE_DIR}/reduced_dig.yaml ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(run.kill_and_resume PROPERTIES FIXTURES_REQUIRED "reduced_pile;reduced_dig"
  LABELS run ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 1200)
add_test(NAME run.cut_pile COMMAND run_tests --gtest_filter=RunPipeline.ACutSlope*)
set_tests_properties(run.cut_pile PROPERTIES LABELS run ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 300)
add_test(NAME run.level_bed COMMAND run_tests --gtest_filter=LevelBed.*)
set_tests_properties(run.level_bed PROPERTIES LABELS run ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 300)
add_test(NAME run.gate_lift COMMAND run_tests --gtest_filter=GateLift.*)
set_tests_properties(run.gate_lift PROPERTIES LABELS run ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 300)
add_test(NAME run.bad_scenes COMMAND run_tests --gtest_filter=RunCommand.*)
set_tests_properties(run.bad_scenes PROPERTIES LABELS run ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 120)
add_test(NAME run.kill_and_resume_trajectory
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_and_resume_trajectory.sh $<TARGET_FILE:bucketdem>
          ${PROJECT_SOURCE_DIR}/scenes/small-dig.yaml ${CMAKE_CURRENT_BINARY_DIR}/work-trajectory)
set_tests_properties(run.kill_and_resume_trajectory PROPERTIES LABELS run ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 600)
# Resume is exact for every scene kind of the small dig: killed by the test hook after a
# checkpoint at three dig times (four rendering), resumed on the other thread count, every
# file compared, the video included (resume_exact.sh); the pile is made once for the kinds on the whole domain
set(RESUME_WORK ${CMAKE_CURRENT_BINARY_DIR}/work-resume)
add_test(NAME run.resume_exact_pile
  COMMAND $<TARGET_FILE:bucketdem> run ${PROJECT_SOURCE_DIR}/scenes/small-dig.yaml --pile-only --quiet --force
          --out ${RESUME_WORK}/pile --cache ${RESUME_WORK}/cache)
set_tests_properties(run.resume_exact_pile PROPERTIES FIXTURES_SETUP resume_pile LABELS run
  ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 300)
foreach(kind csv operator render half)
  add_test(NAME run.resume_exact.${kind}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/resume_exact.sh ${kind} $<TARGET_FILE:bucketdem>
            ${PROJECT_SOURCE_DIR}/scenes/small-dig.yaml ${RESUME_WORK}/cache ${RESUME_WORK}/${kind}
            $<TARGET_FILE:video_frames>)
  set_tests_properties(run.resume_exact.${kind} PROPERTIES FIXTURES_REQUIRED resume_pile LABELS run
    ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 600)
endforeach()
# a run whose outputs do not fit on its disk is refused at its start (exit 5)
add_test(NAME run.small_disk
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/small_disk.sh $<TARGET_FILE:bucketdem>
          ${PROJECT_SOURCE_DIR}/scenes/small-dig.yaml ${RESUME_WORK}/cache ${CMAKE_CURRENT_BINARY_DIR}/work-small-disk)
set_tests_properties(run.small_disk PROPERTIES FIXTURES_REQUIRED resume_pile LABELS run
  ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 300 SKIP_RETURN_CODE 77)
# ParaView (pvpython) opens the snapshots' collections and the contact network: a documented
# check (docs/run-output.md), skipped where ParaView is not installed (it is not a build dependency)
add_test(NAME paraview.open_outputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview_check.sh $<TARGET_FILE:bucketdem>
          ${PROJECT_SOURCE_DIR}/scenes/small-dig.yaml ${CMAKE_CURRENT_BINARY_DIR}/work-paraview)
set_tests_properties(paraview.open_outputs PROPERTIES LABELS paraview ENVIRONMENT "${RUN_TEST_ENV}" TIMEOUT 300
  SKIP_RETURN_CODE 77)
