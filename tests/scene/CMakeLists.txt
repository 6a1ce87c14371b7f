file(GLOB SCENE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(SCENE_TEST_SOURCES)
  add_executable(scene_tests ${SCENE_TEST_SOURCES})
  find_package(LibXml2 REQUIRED)  # to read the ParaView files back as XML
  target_link_libraries(scene_tests PRIVATE bucketdem_scene GTest::gtest_main LibXml2::LibXml2 bucketdem_warnings)
  target_compile_definitions(scene_tests PRIVATE BUCKETDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(scene_tests PROPERTIES LABELS scene ENVIRONMENT OMP_WAIT_POLICY=PASSIVE DISCOVERY_TIMEOUT 60)
endif()
