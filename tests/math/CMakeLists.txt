add_executable(math_tests quat_algebra_test.cpp quat_rotation_test.cpp quat_matrix_test.cpp quat_slerp_test.cpp)
target_link_libraries(math_tests PRIVATE qs_math GTest::gtest_main)
gtest_discover_tests(math_tests PROPERTIES LABELS unit)
