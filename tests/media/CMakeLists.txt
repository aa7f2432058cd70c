# Media tests (src/media: PNG, run-only deflate, video, GIF palettes, contact sheets, text stamps): no
# GPU, label unit. The CLI-level checks of the same files are in tests/render (render.video_cli).
add_executable(media_png_tests png_encode_test.cpp text_stamp_test.cpp)
target_link_libraries(media_png_tests PRIVATE qs_defaults qs_media GTest::gtest_main)
target_compile_definitions(media_png_tests PRIVATE
                           QS_TEST_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden/lvp-mesa22.3.6-llvm15")
gtest_discover_tests(media_png_tests PROPERTIES LABELS unit)

# Run-only deflate, checked by inflaters that are not ours (zlib, libdeflate).
find_package(ZLIB REQUIRED)
add_executable(media_run_deflate_tests run_deflate_test.cpp)
target_link_libraries(media_run_deflate_tests PRIVATE qs_defaults qs_media PkgConfig::DEFLATE ZLIB::ZLIB
                                                      GTest::gtest_main)
gtest_discover_tests(media_run_deflate_tests PROPERTIES LABELS unit)

# Videos, GIF palettes, contact sheets: round trips through FFmpeg's decoders, no GPU.
add_executable(media_video_tests video_test.cpp)
target_link_libraries(media_video_tests PRIVATE qs_defaults qs_media qs_base qs_test_support PkgConfig::FFMPEG
                                                GTest::gtest_main)
gtest_discover_tests(media_video_tests PROPERTIES LABELS unit)
