# Header-only helpers shared by the suites, included as "support/<name>.h":
#   files.h         ScratchDir (a self-removing temp directory), read_file
#   random_quat.h   seeded random quaternions/vectors and the QuatNear/VecNear assertions (needs qs_math)
#   mesh_shapes.h   icosphere, outward_fraction (needs qs_assets)
#   gltf_builder.h  small hand-built glTF/GLB files
#   errors.h        error_of<E>(f): the message f throws, for tests of error wording
#   cubic_tracks.h  tracks with CUBICSPLINE translation and rotation and a STEP scale (needs qs_anim)
# A suite links qs_test_support plus the layer a header it uses is about.
add_library(qs_test_support INTERFACE)
target_include_directories(qs_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(qs_test_support INTERFACE GTest::gtest)
# anim/skeleton.h's definitions for the rig tests and the skin fuzz target while qs_anim has no
# skeleton source (the skeleton branch, issue 22, adds one); then the real ones take over and this is empty.
file(READ ${PROJECT_SOURCE_DIR}/src/CMakeLists.txt qs_src_lists)
string(REGEX MATCH "qs_layer\\(anim[^)]*skeleton[^)]*\\)" qs_anim_has_skeleton "${qs_src_lists}")
if(qs_anim_has_skeleton OR EXISTS ${PROJECT_SOURCE_DIR}/src/anim/skeleton.cpp)
  add_library(qs_skeleton_local INTERFACE)
else()
  add_library(qs_skeleton_local STATIC skeleton_local.cpp)
  target_link_libraries(qs_skeleton_local PUBLIC qs_anim PRIVATE qs_defaults)
endif()
