file(GLOB APP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(APP_TEST_SOURCES)
  add_executable(app_tests ${APP_TEST_SOURCES})
  target_link_libraries(app_tests PRIVATE bucketdem_app GTest::gtest_main bucketdem_warnings)
  target_compile_definitions(app_tests PRIVATE BUCKETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BUCKETDEM_BINARY="$<TARGET_FILE:bucketdem>")
  add_dependencies(app_tests bucketdem)
  gtest_discover_tests(app_tests PROPERTIES LABELS app ENVIRONMENT OMP_WAIT_POLICY=PASSIVE DISCOVERY_TIMEOUT 60)
endif()
