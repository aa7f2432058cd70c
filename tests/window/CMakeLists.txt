# The desktop demo: pure-logic unit tests (camera, file watcher, keyframe editor) and, when the
# executable exists, window tests under Xvfb (not label unit: they need X and Vulkan).
add_executable(window_unit_tests camera_test.cpp file_watcher_test.cpp demo_keyframes_test.cpp
  ${PROJECT_SOURCE_DIR}/src/app/demo_keyframes.cpp
  ${PROJECT_SOURCE_DIR}/src/app/camera.cpp
  ${PROJECT_SOURCE_DIR}/src/app/file_watcher.cpp)
target_include_directories(window_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(window_unit_tests PRIVATE qs_io qs_anim GTest::gtest_main)
gtest_discover_tests(window_unit_tests PROPERTIES LABELS unit)
