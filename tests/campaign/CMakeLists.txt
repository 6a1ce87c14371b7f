# bucketdem campaign on this machine and on a one-node Slurm started by the test (as root)
add_test(NAME campaign.local_and_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_executors.sh $<TARGET_FILE:bucketdem> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(campaign.local_and_slurm PROPERTIES LABELS campaign ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE"
  TIMEOUT 900 RUN_SERIAL TRUE)
