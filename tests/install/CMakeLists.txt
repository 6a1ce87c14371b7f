# cmake --install into a temporary prefix, then the installed binary run from a folder outside
# the source tree: it must name P/share/bucketdem as its data and run a bench and a scene from it,
# and, with the source tree and the build folder out of sight (a mount namespace), a rendered dig.
add_test(NAME install.relocated
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR})
set_tests_properties(install.relocated PROPERTIES LABELS install ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
  TIMEOUT 300 SKIP_RETURN_CODE 77)
