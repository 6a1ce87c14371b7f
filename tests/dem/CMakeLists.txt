file(GLOB DEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(dem_tests ${DEM_TEST_SOURCES})
target_link_libraries(dem_tests PRIVATE bucketdem_dem GTest::gtest_main bucketdem_warnings)
gtest_discover_tests(dem_tests PROPERTIES LABELS dem DISCOVERY_TIMEOUT 60)
