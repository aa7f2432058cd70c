# Mesh loaders, mesh utilities, the procedural textures, glTF animation import and export. No Vulkan:
# everything here is label unit.
add_executable(assets_tests
  mesh_utils_test.cpp skull_txt_test.cpp obj_loader_test.cpp gltf_loader_test.cpp load_mesh_test.cpp
  textures_test.cpp hostile_files_test.cpp gltf_animation_test.cpp gltf_animation_mutation_test.cpp
  gltf_export_test.cpp gltf_scene_tree_test.cpp gltf_skin_test.cpp m3d_loader_test.cpp m3d_bad_files_test.cpp)
target_link_libraries(assets_tests PRIVATE
  qs_defaults qs_assets qs_io qs_texgen qs_test_support GTest::gtest_main)
target_compile_definitions(assets_tests PRIVATE QS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(assets_tests PROPERTIES LABELS unit)
