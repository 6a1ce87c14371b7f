# libFuzzer targets for the readers of untrusted input (scripts/fuzz.sh builds and runs
# them). A project of its own, built with clang, ASan and UBSan, from only the sources
# the readers need: the engine and the scene layer, the measured-data readers and the
# PNG reader (no GL, fonts, video or the app).
cmake_minimum_required(VERSION 3.25)
project(bucketdem_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): CMAKE_CXX_COMPILER=clang++")
endif()

set(SRC ${CMAKE_CURRENT_SOURCE_DIR}/../src)
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(-O1 -g ${SANITIZE} -fsanitize=fuzzer-no-link -ffp-contract=off)
add_link_options(${SANITIZE})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(ZLIB REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

file(GLOB DEM_SOURCES CONFIGURE_DEPENDS ${SRC}/dem/*.cpp)
file(GLOB SCENE_SOURCES CONFIGURE_DEPENDS ${SRC}/scene/*.cpp)
# the scene layer's writers and the pile's and the dig's machinery: no target's link pulls
# them in (the linker's map of every target; the four VTK and contact-network writers'
# headers no other source here includes), so compiling them would only cost CI time
foreach(unused contact_network csv_writer data_dir json_file load_cell_recorder operator_model output_folder
        particle_fill pile_figures pile_protocol planar_pose pvd_collection settling vtk_contacts vtk_tool)
  list(REMOVE_ITEM SCENE_SOURCES ${SRC}/scene/${unused}.cpp)
endforeach()
add_library(fuzz_readers STATIC ${DEM_SOURCES} ${SCENE_SOURCES}
  ${SRC}/analysis/measured_csv.cpp ${SRC}/analysis/measured_metadata.cpp ${SRC}/analysis/measured_data.cpp
  ${SRC}/analysis/record.cpp ${SRC}/analysis/record_checks.cpp ${SRC}/analysis/validation_error.cpp
  ${SRC}/render/png_io.cpp)
target_include_directories(fuzz_readers PUBLIC ${SRC} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(fuzz_readers PRIVATE BUCKETDEM_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(fuzz_readers PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX yaml-cpp assimp::assimp nlohmann_json::nlohmann_json ZLIB::ZLIB PNG::PNG)

foreach(target scene measured_csv trajectory_csv checkpoint hull_readers vtp png)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE fuzz_readers -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${target} PRIVATE BUCKETDEM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
endforeach()
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE fuzz_readers)
target_compile_definitions(fuzz_make_seeds PRIVATE BUCKETDEM_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/..")
