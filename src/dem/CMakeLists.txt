# bucketdem_dem: the physics engine. Knows nothing of files, YAML, GL or plots.
file(GLOB BUCKETDEM_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bucketdem_dem STATIC ${BUCKETDEM_DEM_SOURCES})
target_include_directories(bucketdem_dem PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bucketdem_dem PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE bucketdem_warnings)
