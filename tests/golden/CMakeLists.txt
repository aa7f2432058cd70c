# Golden-image tests: each case in cases.txt renders through the real executable with --validate and is
# compared with tests/golden/<driver key>/<case>.png. Outputs (actual/expected/diff, results.json,
# index.html) go to <build>/golden-out/<driver key>/<case>/. CTest never writes goldens; the
# rebaseline_goldens target does, for the current driver key only.
add_library(qs_golden_compare STATIC compare.cpp)
target_link_libraries(qs_golden_compare PUBLIC qs_assets PRIVATE qs_defaults)
target_include_directories(qs_golden_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(qs_golden golden_tool.cpp)
target_link_libraries(qs_golden PRIVATE qs_defaults qs_golden_compare qs_assets CLI11::CLI11)

add_executable(golden_compare_tests compare_test.cpp)
target_link_libraries(golden_compare_tests PRIVATE qs_defaults qs_golden_compare GTest::gtest_main)
gtest_discover_tests(golden_compare_tests PROPERTIES LABELS unit)

set(golden_args --quatskull $<TARGET_FILE:quatskull> --cases ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt
    --goldens ${CMAKE_CURRENT_SOURCE_DIR} --out ${CMAKE_BINARY_DIR}/golden-out
    --skull ${PROJECT_SOURCE_DIR}/assets/models/skull.glb)
# Pin lavapipe (other ICDs are installed here) for every golden render.
set(golden_env VK_DRIVER_FILES=${QS_LVP_ICD} VK_ICD_FILENAMES=${QS_LVP_ICD})

file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt case_lines REGEX "^[^#]")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt)
foreach(line ${case_lines})
  string(REGEX MATCH "^[A-Za-z0-9_]+" name "${line}")
  if(name)
    add_test(NAME golden.${name} COMMAND qs_golden run ${golden_args} --case ${name})
    set_tests_properties(golden.${name} PROPERTIES LABELS golden ENVIRONMENT "${golden_env}" TIMEOUT 120)
  endif()
endforeach()

add_custom_target(rebaseline_goldens
  COMMAND ${CMAKE_COMMAND} -E env ${golden_env} $<TARGET_FILE:qs_golden> rebaseline ${golden_args}
  DEPENDS quatskull qs_golden qs_shaders
  COMMENT "Rendering goldens for the current driver key into tests/golden/ (review them before committing)"
  USES_TERMINAL)
