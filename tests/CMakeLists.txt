# One subfolder per suite; tests/support holds the helpers the suites share.
include(GoogleTest)
# The lavapipe ICD that every test that touches Vulkan is pinned to.
set(QS_LVP_ICD /usr/share/vulkan/icd.d/lvp_icd.x86_64.json CACHE FILEPATH "lavapipe ICD json")
# QS_TEST_SUITES (e.g. "math;anim") builds only those suites; empty = all.
set(QS_TEST_SUITES "" CACHE STRING "Only these test suites (folder names); empty = all")

add_subdirectory(support)
# golden before window: the window suite reuses the golden comparator when it is configured.
set(qs_suites anim assets base cli docs fuzz gltf golden gpu install io math media render skullgen window)
foreach(suite ${qs_suites})
  if(NOT QS_TEST_SUITES OR suite IN_LIST QS_TEST_SUITES)
    add_subdirectory(${suite})
  endif()
endforeach()

# The layers' include directions (tools/check-layers.py over src/; label lint, and unit so that the
# default test runs include it), and the checker's own self-test on planted violations.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME lint.layers COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-layers.py
                                  ${PROJECT_SOURCE_DIR}/src)
add_test(NAME lint.layers_self_test COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-layers.py
                                            --self-test)
# No file in src/ over 500 lines (function length is clang-tidy's readability-function-size, CI step 2).
add_test(NAME lint.file_sizes COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check-file-sizes.py
                                      ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(lint.layers lint.layers_self_test lint.file_sizes PROPERTIES LABELS "lint;unit" TIMEOUT 60)
