# CLI tests: run the real quatskull executable (so NOT label "unit"; they need no GPU or display).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
foreach(group PoseTest CheckTest GeneralTest MethodTest CubicTest M3dTest)
  add_test(NAME cli.${group}
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py $<TARGET_FILE:quatskull>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/assets/animations/skull.json ${group})
  set_tests_properties(cli.${group} PROPERTIES LABELS cli TIMEOUT 120)
endforeach()
# `render` as a CI script runs it (no TTY): on lavapipe, pinned like the render tests.
add_test(NAME cli.RenderTest
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.py $<TARGET_FILE:quatskull>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data ${PROJECT_SOURCE_DIR}/assets/animations/skull.json RenderTest)
set_tests_properties(cli.RenderTest PROPERTIES LABELS "cli;render" TIMEOUT 300
                     ENVIRONMENT "VK_DRIVER_FILES=${QS_LVP_ICD};VK_ICD_FILENAMES=${QS_LVP_ICD}")
