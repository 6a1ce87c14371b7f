# cmake --install into a temporary prefix, then the installed binary run from a folder outside
# the source tree: it must name P/share/bucketdem as its data and run a bench and a scene from it,
# and, with the source tree and the build folder out of sight (a mount namespace), a rendered dig
# and bucketdem-demo --quick.
add_test(NAME install.relocated
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR})
set_tests_properties(install.relocated PROPERTIES LABELS install ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
  TIMEOUT 600 SKIP_RETURN_CODE 77)

# The whole installed demo (P/bin/bucketdem-demo), run that way from /tmp: about 10 minutes
# on two cores, so label long (not in the suite).
add_test(NAME install.demo
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/demo_test.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.demo PROPERTIES LABELS "install;long" ENVIRONMENT OMP_WAIT_POLICY=PASSIVE
  TIMEOUT 3600 SKIP_RETURN_CODE 77)
