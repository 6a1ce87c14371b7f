# bucketdem: the command-line tool. Each subcommand lives in its own *_command.cpp.
file(GLOB BUCKETDEM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(bucketdem ${BUCKETDEM_APP_SOURCES})
target_link_libraries(bucketdem PRIVATE bucketdem_dem bucketdem_scene bucketdem_render bucketdem_warnings)
target_compile_definitions(bucketdem PRIVATE BUCKETDEM_VERSION="${PROJECT_VERSION}"
  BUCKETDEM_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
# the binary sits at build/bucketdem, where the README's commands expect it
set_target_properties(bucketdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
