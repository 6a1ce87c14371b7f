# bucketdem_analysis: measured data (format, validation, preprocessing), phases,
# metrics, comparison with a scatter band, instrumental effects and their fits (issue 4).
# Stands on the scene layer (atomic files now; runs of scenes for diagnose later).
find_package(yaml-cpp REQUIRED)
# calibration's derivative-free bounded optimiser (Debian libnlopt-cxx-dev)
find_package(NLopt REQUIRED)
# the Student t quantile of the replicates' prediction band (header-only Boost.Math, Debian libboost-math-dev)
find_package(Boost 1.74 REQUIRED)
file(GLOB BUCKETDEM_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bucketdem_analysis STATIC ${BUCKETDEM_ANALYSIS_SOURCES})
target_include_directories(bucketdem_analysis PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bucketdem_analysis PUBLIC bucketdem_scene Eigen3::Eigen PUBLIC bucketdem_render PRIVATE yaml-cpp NLopt::nlopt Boost::headers bucketdem_warnings)
