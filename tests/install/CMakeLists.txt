# `cmake --install` into a scratch prefix, then run the installed quatskull from another directory:
# proves assets and SPIR-V are found relative to the executable after install, and that the docs
# (README, LICENSE, docs/keyframes-format.md) are installed under share/doc/quatskull.
add_test(NAME install.runs_from_any_directory
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
          -DWORK=${CMAKE_CURRENT_BINARY_DIR}/elsewhere -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install.runs_from_any_directory PROPERTIES LABELS install
  ENVIRONMENT "VK_DRIVER_FILES=${QS_LVP_ICD}")
