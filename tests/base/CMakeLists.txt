add_executable(base_tests atomic_file_test.cpp format_number_test.cpp json_write_test.cpp read_file_test.cpp)
target_link_libraries(base_tests PRIVATE qs_defaults qs_base qs_test_support GTest::gtest_main)
gtest_discover_tests(base_tests PROPERTIES LABELS unit)
