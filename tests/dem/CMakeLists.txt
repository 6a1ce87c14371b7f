file(GLOB DEM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(dem_tests ${DEM_TEST_SOURCES})
target_link_libraries(dem_tests PRIVATE bucketdem_dem GTest::gtest_main bucketdem_warnings)
# ctest runs two test processes at once on 2 cores: OpenMP threads that spin at
# barriers would steal the cores from the working ones, so they sleep instead
gtest_discover_tests(dem_tests PROPERTIES LABELS dem ENVIRONMENT OMP_WAIT_POLICY=PASSIVE DISCOVERY_TIMEOUT 60)
