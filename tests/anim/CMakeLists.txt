add_executable(anim_tests skeleton_test.cpp skinning_test.cpp clip_test.cpp compare_test.cpp cubic_test.cpp sampler_test.cpp playback_test.cpp track_test.cpp handedness_test.cpp)
target_link_libraries(anim_tests PRIVATE qs_defaults qs_anim qs_test_support GTest::gtest_main)
gtest_discover_tests(anim_tests PROPERTIES LABELS unit)
