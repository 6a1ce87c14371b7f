# The corpus of bad inputs (cases.txt, inputs/): every case a process of the real binary,
# refused with a documented exit code and a first stderr line that names the fault.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME bad_inputs.corpus
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_cases.py $<TARGET_FILE:bucketdem>
          ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(bad_inputs.corpus PROPERTIES LABELS app TIMEOUT 600)
