# bucketdem campaign on this machine and on a one-node Slurm started by the test (as root)
add_test(NAME campaign.local_and_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_executors.sh $<TARGET_FILE:bucketdem> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(campaign.local_and_slurm PROPERTIES LABELS campaign ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE"
  TIMEOUT 900 RUN_SERIAL TRUE)

# diagnose, calibrate and calibrate-repose in this process, side by side and on the one-node Slurm
add_test(NAME campaign.analysis_executors
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analysis_executors.sh $<TARGET_FILE:bucketdem> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/analysis-work)
set_tests_properties(campaign.analysis_executors PROPERTIES LABELS campaign ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE"
  TIMEOUT 900 RUN_SERIAL TRUE)
