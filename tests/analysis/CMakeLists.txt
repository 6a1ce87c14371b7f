# analysis tests (issue 4): measured-data validation, preprocessing, phases, metrics, fits.
file(GLOB ANALYSIS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(analysis_tests ${ANALYSIS_TEST_SOURCES})
target_link_libraries(analysis_tests PRIVATE bucketdem_analysis GTest::gtest_main bucketdem_warnings)
target_compile_definitions(analysis_tests PRIVATE BUCKETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(analysis_tests PROPERTIES LABELS analysis DISCOVERY_TIMEOUT 60)
