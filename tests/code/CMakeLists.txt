# Checks on the source itself. The function length limit: no function in src/ over 120 lines,
# but the geometry kernels named in function_length_allowed.txt (each says why at its definition).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME code.function_length
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/long-functions.py --limit 120
          --allow ${CMAKE_CURRENT_SOURCE_DIR}/function_length_allowed.txt --root ${PROJECT_SOURCE_DIR}
          ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(code.function_length PROPERTIES LABELS code)
add_test(NAME code.function_length_scan
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/long_functions_selftest.py
          ${PROJECT_SOURCE_DIR}/scripts/long-functions.py)
set_tests_properties(code.function_length_scan PROPERTIES LABELS code)
# The key tables of docs/scene-format.md and docs/rendering.md are `bucketdem keys` on the
# shipped scenes: a key added, removed or changed in a reader fails here until the page is
# rewritten (scripts/scene-format-tables.py build/bucketdem)
add_test(NAME code.scene_format_tables
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/scene-format-tables.py $<TARGET_FILE:bucketdem> --check)
set_tests_properties(code.scene_format_tables PROPERTIES LABELS code)
