# bucketdem_scene: scene files, assets, pile protocol, tools, trajectories, recorders.
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(ZLIB REQUIRED)
# JSON writing and reading (header-only, Debian nlohmann-json3-dev)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB BUCKETDEM_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bucketdem_scene STATIC ${BUCKETDEM_SCENE_SOURCES})
target_include_directories(bucketdem_scene PUBLIC ${PROJECT_SOURCE_DIR}/src)
# data_dir()'s last resort: the source tree, for the binary in the build tree
target_compile_definitions(bucketdem_scene PRIVATE BUCKETDEM_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bucketdem_scene PUBLIC bucketdem_dem yaml-cpp assimp::assimp nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB bucketdem_warnings)
