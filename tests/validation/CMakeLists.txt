# The paper's validation table (scripts/paper-validation.py) on run folders of known figures.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME validation.paper_table
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/paper_validation_test.py
          ${PROJECT_SOURCE_DIR}/scripts/paper-validation.py)
set_tests_properties(validation.paper_table PROPERTIES LABELS code)
# The blade check's theory and table (scripts/earth_pressure.py, scripts/blade-forces.py).
add_test(NAME validation.blade_forces
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/blade_forces_test.py
          ${PROJECT_SOURCE_DIR}/scripts/blade-forces.py)
set_tests_properties(validation.blade_forces PROPERTIES LABELS code)
# The grain-size trend's table (scripts/grain-size-trend.py).
add_test(NAME validation.grain_size_trend
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/grain_size_trend_test.py
          ${PROJECT_SOURCE_DIR}/scripts/grain-size-trend.py)
set_tests_properties(validation.grain_size_trend PROPERTIES LABELS code)
