# `cmake --install --strip` into a scratch prefix, then run the installed quatskull from another
# directory: proves assets and SPIR-V are found relative to the executable after install, that the
# binary carries no debug information, and that README, LICENSE and all of docs/ are installed under
# share/doc/quatskull with every link in them resolving there (tools/check-links.py --installed), and
# that the bundled demonstration clips are installed and found by name.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(QS_READELF readelf REQUIRED)
find_program(QS_XVFB_RUN xvfb-run)  # optional: the installed window plays a bundled clip under it
add_test(NAME install.runs_from_any_directory
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix -DPYTHON=${Python3_EXECUTABLE} -DREADELF=${QS_READELF}
          -DXVFB_RUN=${QS_XVFB_RUN}
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/elsewhere -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install.runs_from_any_directory PROPERTIES LABELS install RESOURCE_LOCK xvfb
  ENVIRONMENT "VK_DRIVER_FILES=${QS_LVP_ICD}")
