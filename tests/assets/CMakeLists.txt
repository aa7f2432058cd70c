# Mesh loaders, mesh utilities and the procedural textures. No Vulkan: everything here is label unit.
add_executable(assets_tests
  mesh_utils_test.cpp skull_txt_test.cpp obj_loader_test.cpp gltf_loader_test.cpp load_mesh_test.cpp
  textures_test.cpp hostile_files_test.cpp gltf_animation_test.cpp gltf_export_test.cpp)
target_include_directories(assets_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(assets_tests PRIVATE qs_assets qs_io qs_texgen GTest::gtest_main)
target_compile_definitions(assets_tests PRIVATE
  QS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  QS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(assets_tests PROPERTIES LABELS unit)
