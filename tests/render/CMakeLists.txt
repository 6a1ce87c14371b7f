# render tests (issue 5): small deterministic scenes, no simulation, no GPU or display.
file(GLOB RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(render_tests ${RENDER_TEST_SOURCES})
find_package(PkgConfig REQUIRED)
pkg_check_modules(RENDER_TEST_LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
find_package(ZLIB REQUIRED)  # png_io_test writes a 16-bit PNG by hand
target_link_libraries(render_tests PRIVATE bucketdem_render bucketdem_glad bucketdem_warnings GTest::gtest_main
                      PkgConfig::RENDER_TEST_LIBAV ZLIB::ZLIB)
target_compile_definitions(render_tests PRIVATE
  BUCKETDEM_RENDER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# OSMesa by default; the EGL backend gets its own process (one GL library per process)
gtest_discover_tests(render_tests PROPERTIES LABELS render ENVIRONMENT BUCKETDEM_GL=osmesa
                     DISCOVERY_TIMEOUT 30)
add_test(NAME render_tests_egl_backend COMMAND render_tests --gtest_filter=GlContext.*)
set_tests_properties(render_tests_egl_backend PROPERTIES LABELS render ENVIRONMENT BUCKETDEM_GL=egl)
