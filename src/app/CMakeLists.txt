# bucketdem: the command-line tool. Each subcommand lives in its own *_command.cpp;
# everything but main.cpp is the library bucketdem_app, so that tests/app can link it.
file(GLOB BUCKETDEM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM BUCKETDEM_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(bucketdem_app STATIC ${BUCKETDEM_APP_SOURCES})
target_include_directories(bucketdem_app PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bucketdem_app PUBLIC bucketdem_dem bucketdem_scene bucketdem_render bucketdem_analysis CLI11::CLI11
  PRIVATE bucketdem_warnings)
target_compile_definitions(bucketdem_app PUBLIC BUCKETDEM_VERSION="${PROJECT_VERSION}")

add_executable(bucketdem main.cpp)
target_link_libraries(bucketdem PRIVATE bucketdem_app bucketdem_warnings)
# the binary sits at build/bucketdem, where the README's commands expect it
set_target_properties(bucketdem PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
