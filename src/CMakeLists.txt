# One static library per layer; dependencies go one way: base <- math <- anim <- io/assets <- media/gpu <-
# render <- app (tools/check-layers.py, run by CTest as lint.layers, fails on an include against it).
# media is pixels in, files out (PNG, video, contact sheets: no Vulkan, no GLFW); render hands its
# frames to a media::FrameSink and knows no codec.
# qs_layer(<name> SOURCES <files in <name>/> [DEPS <public deps>] [PRIVATE_DEPS <deps only its .cpp use>])
# makes qs_<name>. DEPS are the libraries the layer's own files include (headers: DEPS; .cpp only:
# PRIVATE_DEPS), not what arrives through another layer. The app (a core library and two front ends)
# has its own src/app/CMakeLists.txt.
function(qs_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  list(TRANSFORM L_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/${name}/)
  add_library(qs_${name} STATIC ${L_SOURCES})
  target_include_directories(qs_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(qs_${name} PUBLIC ${L_DEPS} PRIVATE qs_defaults ${L_PRIVATE_DEPS})
endfunction()

qs_layer(base SOURCES atomic_file.cpp format_number.cpp json_write.cpp read_file.cpp)
qs_layer(math SOURCES affine.cpp dual_quat.cpp quat.cpp DEPS qs_glm)
qs_layer(anim
  SOURCES clip.cpp clip_build.cpp compare.cpp default_clip.cpp handedness.cpp playback.cpp skeleton.cpp skinning.cpp
  DEPS qs_math
  PRIVATE_DEPS qs_base)
qs_layer(io
  SOURCES diagnostic.cpp json.cpp json_value.cpp keyframes_authored.cpp keyframes_file.cpp keyframes_json.cpp keyframes_writer.cpp suggest.cpp
  DEPS qs_anim qs_base
  PRIVATE_DEPS qs_math)
qs_layer(assets
  SOURCES gltf_anim_data.cpp gltf_animation.cpp gltf_animation_extras.cpp gltf_export.cpp gltf_loader.cpp
          gltf_rig_tree.cpp gltf_scan.cpp gltf_scene_tree.cpp gltf_skin.cpp gltf_skinned_model.cpp image.cpp
          load_mesh.cpp m3d_loader.cpp m3d_skeleton.cpp mesh_utils.cpp obj_loader.cpp shapes.cpp skinned_load.cpp skull_txt.cpp textures.cpp
  DEPS qs_glm qs_base qs_anim
  PRIVATE_DEPS TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader PkgConfig::SPNG)
qs_layer(gpu
  SOURCES allocator.cpp context.cpp handle.cpp image_ops.cpp pipeline.cpp resources.cpp suballoc.cpp swapchain.cpp
          validation_allow.cpp vk.cpp
  DEPS Vulkan::Vulkan)
qs_layer(media
  SOURCES contact_sheet.cpp frame_worker.cpp gif_palette.cpp png_encode.cpp png_writer.cpp run_deflate.cpp text_stamp.cpp
          video_encode.cpp video_file.cpp
  DEPS qs_assets Threads::Threads
  PRIVATE_DEPS qs_base PkgConfig::DEFLATE PkgConfig::IMGUI PkgConfig::FFMPEG)
qs_layer(render
  SOURCES capture.cpp cell_cull.cpp compare_grid.cpp offscreen_target.cpp renderer.cpp renderer_setup.cpp scene.cpp
          skinning_resources.cpp static_layer.cpp window_target.cpp
  DEPS qs_gpu qs_media qs_assets qs_anim qs_glm)

# The app: a core library, the CLI front end (the quatskull executable) and the window front end.
add_subdirectory(app)

# Make build/share/quatskull/assets point at the source assets so edits are picked up at once.
file(MAKE_DIRECTORY ${QS_BUILD_DATA_DIR})
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/assets ${QS_BUILD_DATA_DIR}/assets SYMBOLIC)
