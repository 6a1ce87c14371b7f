# bucketdem_render: headless OpenGL renderer (issue 5). Reads a render::FrameScene (frame.h),
# never the step loop. The GL backend (OSMesa or EGL) is dlopen'ed at run time, so no binary
# links libOSMesa and libGL together; GL functions come from a glad loader generated here.
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)

# --- GL loader: glad 2 (Debian's python3-glad), generated into the build tree ----------------
enable_language(C)
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_OUT ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_OUT}/src/gl.c ${GLAD_OUT}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --api gl:core=3.3 --out-path ${GLAD_OUT} --reproducible c
  COMMENT "Generating the GL 3.3 core loader with glad"
  VERBATIM)
add_library(bucketdem_glad STATIC ${GLAD_OUT}/src/gl.c)
target_include_directories(bucketdem_glad PUBLIC ${GLAD_OUT}/include)
set_target_properties(bucketdem_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- shaders: embedded at build time so the binary works from anywhere -----------------------
file(GLOB BUCKETDEM_SHADER_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag)
list(SORT BUCKETDEM_SHADER_FILES)
set(EMBEDDED_SHADERS_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_SHADERS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBEDDED_SHADERS_CPP} "-DFILES=${BUCKETDEM_SHADER_FILES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${BUCKETDEM_SHADER_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding GLSL shaders"
  VERBATIM)

file(GLOB BUCKETDEM_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(bucketdem_render STATIC ${BUCKETDEM_RENDER_SOURCES} ${EMBEDDED_SHADERS_CPP})
target_include_directories(bucketdem_render PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(bucketdem_render
  PUBLIC bucketdem_dem
  PRIVATE bucketdem_glad bucketdem_warnings PNG::PNG Freetype::Freetype assimp::assimp
          PkgConfig::LIBAV ${CMAKE_DL_LIBS})
