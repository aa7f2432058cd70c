# The procedural skull: the committed assets/models/skull.glb must be exactly what skullgen makes,
# and must be a clean, closed, correctly wound mesh of the book's size. No Vulkan: label unit.
add_executable(skullgen_tests skull_glb_test.cpp)
target_link_libraries(skullgen_tests PRIVATE
  qs_defaults qs_glm qs_test_support TinyGLTF::TinyGLTF GTest::gtest_main)
target_compile_definitions(skullgen_tests PRIVATE
  QS_SKULLGEN_EXE="$<TARGET_FILE:skullgen>"
  QS_SKULL_GLB="${PROJECT_SOURCE_DIR}/assets/models/skull.glb")
add_dependencies(skullgen_tests skullgen)
gtest_discover_tests(skullgen_tests PROPERTIES LABELS unit TIMEOUT 120)

# The skull's proportions in tools/render-skull-views.sh's views, rendered on lavapipe (label render).
add_executable(skull_views_tests skull_views_test.cpp)
target_link_libraries(skull_views_tests PRIVATE qs_defaults qs_assets qs_test_support GTest::gtest_main)
target_compile_definitions(skull_views_tests PRIVATE
  QS_QUATSKULL_EXE="$<TARGET_FILE:quatskull>"
  QS_RENDER_VIEWS="${PROJECT_SOURCE_DIR}/tools/render-skull-views.sh"
  QS_SKULL_GLB="${PROJECT_SOURCE_DIR}/assets/models/skull.glb")
add_dependencies(skull_views_tests quatskull qs_shaders)
gtest_discover_tests(skull_views_tests PROPERTIES LABELS render TIMEOUT 180
  ENVIRONMENT "VK_DRIVER_FILES=${QS_LVP_ICD};VK_ICD_FILENAMES=${QS_LVP_ICD}")
