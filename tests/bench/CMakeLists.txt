# Micro-benchmarks of the kernels (Google Benchmark). Benchmarks are not tests: never run by CTest.
if(BUCKETDEM_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(BENCH_SOURCES)
    add_executable(bucketdem_microbench ${BENCH_SOURCES})
    target_link_libraries(bucketdem_microbench PRIVATE bucketdem_dem benchmark::benchmark_main bucketdem_warnings)
  endif()
endif()
