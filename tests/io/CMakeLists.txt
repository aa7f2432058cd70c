add_executable(io_tests json_test.cpp json_differential_test.cpp keyframes_errors_test.cpp keyframes_limits_test.cpp
  keyframes_roundtrip_test.cpp keyframes_tracks_test.cpp keyframes_cubic_test.cpp)
target_link_libraries(io_tests PRIVATE qs_defaults qs_io qs_test_support GTest::gtest_main)
target_compile_definitions(io_tests PRIVATE QS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(io_tests PROPERTIES LABELS unit)
# The address-space-limited memory tests run in child processes of their own executable.
add_executable(io_memory_tests keyframes_memory_test.cpp)
target_link_libraries(io_memory_tests PRIVATE qs_defaults qs_io GTest::gtest_main)
gtest_discover_tests(io_memory_tests PROPERTIES LABELS unit TIMEOUT 300)
