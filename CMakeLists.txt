cmake_minimum_required(VERSION 3.25)
project(bucketdem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUCKETDEM_WERROR "Treat warnings as errors (CI)" OFF)
option(BUCKETDEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(BUCKETDEM_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)

# warnings and floating-point discipline, attached PRIVATE to every target
add_library(bucketdem_warnings INTERFACE)
target_compile_options(bucketdem_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${BUCKETDEM_WERROR}>:-Werror>
  # bit-identical results need the same rounding everywhere: no FMA contraction
  -ffp-contract=off)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 CONFIG REQUIRED)  # the subcommands' command lines (src/app/cli.h)

enable_testing()

add_subdirectory(src/dem)
add_subdirectory(src/scene)
add_subdirectory(src/render)
add_subdirectory(src/analysis)
add_subdirectory(src/app)

# cmake --install build --prefix P: P/bin/bucketdem finds its data in P/share/bucketdem
# (scene::data_dir() looks at <exe>/../share/bucketdem, so these two paths go together)
install(TARGETS bucketdem RUNTIME DESTINATION bin)
# P/bin/bucketdem-demo runs the demo with the bucketdem beside it (scripts/demo.sh calls it too)
install(PROGRAMS scripts/bucketdem-demo DESTINATION bin)
install(DIRECTORY assets scenes shaders DESTINATION share/bucketdem)
install(FILES README.md LICENSE CITATION.cff DESTINATION share/doc/bucketdem)

if(BUCKETDEM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
