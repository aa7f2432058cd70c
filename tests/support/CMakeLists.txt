# Header-only helpers shared by the suites, included as "support/<name>.h":
#   files.h         ScratchDir (a self-removing temp directory), read_file
#   random_quat.h   seeded random quaternions/vectors and the QuatNear/VecNear assertions (needs qs_math)
#   mesh_shapes.h   icosphere, outward_fraction (needs qs_assets)
#   gltf_builder.h  small hand-built glTF/GLB files
#   errors.h        error_of<E>(f): the message f throws, for tests of error wording
#   cubic_tracks.h  tracks with CUBICSPLINE translation and rotation and a STEP scale (needs qs_anim)
#   offscreen_frames.h  render_frames (a scene's frames through one offscreen renderer), PixelBox,
#                   near_skull_world (needs qs_render, qs_assets)
# A suite links qs_test_support plus the layer a header it uses is about.
add_library(qs_test_support INTERFACE)
target_include_directories(qs_test_support INTERFACE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(qs_test_support INTERFACE GTest::gtest)
