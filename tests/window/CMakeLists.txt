# The desktop demo: pure-logic unit tests (camera, file watcher, keyframe editor) and, when the
# executable exists, window tests under Xvfb (not label unit: they need X and Vulkan).
add_executable(window_unit_tests camera_test.cpp file_watcher_test.cpp demo_keyframes_test.cpp
  ${PROJECT_SOURCE_DIR}/src/app/demo_keyframes.cpp
  ${PROJECT_SOURCE_DIR}/src/app/camera.cpp
  ${PROJECT_SOURCE_DIR}/src/app/file_watcher.cpp)
target_include_directories(window_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(window_unit_tests PRIVATE qs_io qs_anim GTest::gtest_main)
gtest_discover_tests(window_unit_tests PROPERTIES LABELS unit)

# Screenshot comparison with the golden suite's tolerance (its comparator, compiled here too so this
# suite also works when only "window" is configured).
if(TARGET qs_golden_compare)
  add_executable(qs_window_compare png_compare.cpp)
  target_link_libraries(qs_window_compare PRIVATE qs_golden_compare)
else()
  add_executable(qs_window_compare png_compare.cpp ${PROJECT_SOURCE_DIR}/tests/golden/compare.cpp)
  target_include_directories(qs_window_compare PRIVATE ${PROJECT_SOURCE_DIR}/tests/golden)
  target_link_libraries(qs_window_compare PRIVATE qs_assets)
endif()
