# One GoogleTest executable per source library, mirroring src/.
add_subdirectory(dem)
add_subdirectory(scene)
add_subdirectory(render)
add_subdirectory(analysis)
add_subdirectory(app)
add_subdirectory(run)
add_subdirectory(hidden)
add_subdirectory(bench)
