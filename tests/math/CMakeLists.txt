add_executable(math_tests
  quat_algebra_test.cpp quat_rotation_test.cpp quat_matrix_test.cpp quat_slerp_test.cpp quat_exp_log_test.cpp
  glm_conventions_test.cpp dual_quat_test.cpp)
target_link_libraries(math_tests PRIVATE qs_defaults qs_math qs_test_support GTest::gtest_main)
gtest_discover_tests(math_tests PROPERTIES LABELS unit)
