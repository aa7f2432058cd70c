# Renderer tests. scene_tests, compare_grid_tests and cell_cull_tests need no GPU (label unit); frames_tests renders on
# lavapipe with validation (label render, pinned to the lavapipe ICD). The cli-level checks run the
# executable. The encoders' own tests are in tests/media.
add_executable(render_scene_tests scene_test.cpp)
target_link_libraries(render_scene_tests PRIVATE qs_defaults qs_render GTest::gtest_main)
gtest_discover_tests(render_scene_tests PROPERTIES LABELS unit)

add_executable(render_compare_grid_tests compare_grid_test.cpp)
target_link_libraries(render_compare_grid_tests PRIVATE qs_defaults qs_render GTest::gtest_main)
gtest_discover_tests(render_compare_grid_tests PROPERTIES LABELS unit)

add_executable(render_cell_cull_tests cell_cull_test.cpp)
target_link_libraries(render_cell_cull_tests PRIVATE qs_defaults qs_render GTest::gtest_main)
gtest_discover_tests(render_cell_cull_tests PROPERTIES LABELS unit)

set(render_env VK_DRIVER_FILES=${QS_LVP_ICD} VK_ICD_FILENAMES=${QS_LVP_ICD})
add_executable(render_frames_tests frames_test.cpp)
target_link_libraries(render_frames_tests PRIVATE qs_defaults qs_render qs_app_core GTest::gtest_main)
target_compile_definitions(render_frames_tests PRIVATE QS_TEST_SHADER_DIR="${QS_BUILD_DATA_DIR}/shaders"
                                                      QS_TEST_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
add_dependencies(render_frames_tests qs_shaders)
gtest_discover_tests(render_frames_tests PROPERTIES LABELS render ENVIRONMENT "${render_env}")
# GPU skinning (issue 22): LBS and DQS of the twist rig differ only where the twist is.
add_executable(render_skinning_tests skinning_test.cpp)
target_link_libraries(render_skinning_tests PRIVATE qs_defaults qs_render qs_app_core qs_test_support GTest::gtest_main)
target_compile_definitions(render_skinning_tests PRIVATE QS_TEST_SHADER_DIR="${QS_BUILD_DATA_DIR}/shaders"
                                                        QS_TEST_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
                                                        QS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
add_dependencies(render_skinning_tests qs_shaders)
gtest_discover_tests(render_skinning_tests PROPERTIES LABELS render ENVIRONMENT "${render_env}")
# A glTF node tree (issue 22): each of hier.glb's cubes drawn at its node's world, at two times.
add_executable(render_scene_tree_tests scene_tree_test.cpp)
target_link_libraries(render_scene_tree_tests PRIVATE qs_defaults qs_render qs_app_core qs_test_support GTest::gtest_main)
target_compile_definitions(render_scene_tree_tests PRIVATE QS_TEST_SHADER_DIR="${QS_BUILD_DATA_DIR}/shaders"
                                                           QS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(render_scene_tree_tests qs_shaders)
gtest_discover_tests(render_scene_tree_tests PROPERTIES LABELS render ENVIRONMENT "${render_env}")

# Exit codes of `quatskull render` (the lavapipe ICD pinned unless the test is about a missing one).
function(qs_render_exit name code env)
  add_test(NAME render.${name} COMMAND sh -c "\"$0\" \"$@\" >/dev/null 2>&1; test $? -eq ${code}" $<TARGET_FILE:quatskull> ${ARGN})
  set_tests_properties(render.${name} PROPERTIES LABELS render ENVIRONMENT "${env}" TIMEOUT 60)
endfunction()
set(out ${CMAKE_CURRENT_BINARY_DIR}/exit)
file(MAKE_DIRECTORY ${out})
qs_render_exit(no_vulkan_exit3 3 "VK_DRIVER_FILES=/nonexistent/icd.json;VK_ICD_FILENAMES=/nonexistent/icd.json" render --time 0 --out ${out}/a.png)
qs_render_exit(bad_device_exit2 2 "${render_env}" render --device 7 --time 0 --out ${out}/b.png)
qs_render_exit(bad_size_exit2 2 "${render_env}" render --size 800-600 --out ${out}/c.png)
qs_render_exit(bad_msaa_exit2 2 "${render_env}" render --msaa 8 --out ${out}/d.png)
qs_render_exit(missing_model_exit1 1 "${render_env}" render --model ${out}/none.glb --out ${out}/e.png)
qs_render_exit(huge_sequence_exit2 2 "${render_env}" render --frames 0:100000000:1 --out ${out}/huge)
qs_render_exit(list_devices_exit0 0 "${render_env}" render --list-devices)
# --validate=best-practices: 0 messages outside src/gpu/validation_allow.h, one frame and a 4x-MSAA
# sequence (plain --validate keeps its meaning: sync validation); an unknown mode is a usage error.
qs_render_exit(best_practices_exit0 0 "${render_env}" render --validate=best-practices --time 1 --size 160x120 --out ${out}/bp.png)
qs_render_exit(best_practices_msaa_sequence_exit0 0 "${render_env}" render --validate=best-practices --frames 0:8:1 --size 96x72 --msaa 4 --out ${out}/bp-seq)
qs_render_exit(validate_mode_unknown_exit2 2 "${render_env}" render --validate=everything --time 1 --out ${out}/bp2.png)
qs_render_exit(sequence_validated_exit0 0 "${render_env}" render --validate --frames 0:24:4 --size 96x72 --msaa 4 --clean --out ${out}/seq)
qs_render_exit(bench_round_too_big_exit2 2 "${render_env}" bench --frames 100000 --size 8192x8192)
# --compare: an unknown, repeated or missing method and a size too small for the cells are usage errors.
qs_render_exit(compare_unknown_exit2 2 "${render_env}" render --compare slerp,cubic --out ${out}/g.png)
qs_render_exit(compare_twice_exit2 2 "${render_env}" render --compare nlerp,slerp,nlerp --out ${out}/g.png)
# (An empty argument cannot pass through qs_render_exit: CMake drops empty list elements.)
add_test(NAME render.compare_empty_exit2
  COMMAND sh -c "msg=$(\"$0\" render --compare '' --out \"$1\" 2>&1); rc=$?; echo \"$msg\"; test $rc -eq 2 && echo \"$msg\" | grep -q 'no method given'"
  $<TARGET_FILE:quatskull> ${out}/g.png)
set_tests_properties(render.compare_empty_exit2 PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 60)
qs_render_exit(compare_empty_name_exit2 2 "${render_env}" render --compare slerp,,euler --out ${out}/g.png)
qs_render_exit(compare_too_small_exit2 2 "${render_env}" render --compare slerp,nlerp,lerp,euler,matrix,squad --size 40x40 --out ${out}/g.png)
add_test(NAME render.compare_unknown_lists_the_six COMMAND quatskull render --compare slerp,Squad --out ${out}/g.png)
set_tests_properties(render.compare_unknown_lists_the_six PROPERTIES LABELS render ENVIRONMENT "${render_env}"
  PASS_REGULAR_EXPRESSION "unknown method .Squad. \\(did you mean .squad.\\?\\).*slerp, nlerp, lerp, euler, matrix, squad")
add_test(NAME render.no_vulkan_message COMMAND quatskull render --time 0 --out ${out}/f.png)
set_tests_properties(render.no_vulkan_message PROPERTIES LABELS render
  ENVIRONMENT "VK_DRIVER_FILES=/nonexistent/icd.json;VK_ICD_FILENAMES=/nonexistent/icd.json"
  PASS_REGULAR_EXPRESSION "apt install mesa-vulkan-drivers")
# Files are named by frame number: 0:24:4 writes frame_0000, frame_0004, ..., frame_0020.
add_test(NAME render.sequence_files COMMAND sh -c "test -s \"$0/frame_0000.png\" && test -s \"$0/frame_0020.png\" && test ! -e \"$0/frame_0001.png\" && test ! -e \"$0/frame_0024.png\"" ${out}/seq)
set_tests_properties(render.sequence_files PROPERTIES LABELS render DEPENDS render.sequence_validated_exit0)
# A PNG that cannot be written mid-sequence (a directory sits at frame_0003.png): exit 1 with the error,
# and no validation message, i.e. the frames still in flight completed before their readback buffers
# were destroyed (before the fix this was VUID-vkDestroyBuffer-buffer-00922 and often a crash). The
# count is the run's own line, which --validate prints on failure too: a reworded message cannot pass.
add_test(NAME render.png_error_in_sequence_exit1
  COMMAND sh -c "rm -rf \"$1\" && mkdir -p \"$1/frame_0003.png\" && \"$0\" render --validate --frames 0:40:1 --size 160x120 --out \"$1\" >\"$1.log\" 2>&1; rc=$?; cat \"$1.log\"; test $rc -eq 1 && grep -q 'frame_0003.png' \"$1.log\" && grep -qx 'validation: 0 messages' \"$1.log\""
  $<TARGET_FILE:quatskull> ${out}/pngerr)
set_tests_properties(render.png_error_in_sequence_exit1 PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 60)

# Opaque output without any CPU alpha forcing: the fragment shader writes alpha 1.0, the clear colour's
# alpha is 1, an MSAA resolve averages ones, the blit into the window's BGRA swapchain image keeps
# alpha, and ImGui blends alpha as src + dst * (1 - src), which stays 1 over an opaque image.
add_executable(qs_png_opaque png_opaque.cpp)
target_link_libraries(qs_png_opaque PRIVATE qs_defaults qs_assets)
add_test(NAME render.opaque_png_msaa4
  COMMAND sh -c "\"$0\" render --validate --time 3 --size 160x120 --msaa 4 --out \"$2/opaque_msaa4.png\" && \"$1\" \"$2/opaque_msaa4.png\""
  $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_opaque> ${out})
set_tests_properties(render.opaque_png_msaa4 PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 60)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  # The overlay screenshot is read back from the B8G8R8A8 swapchain image after the ImGui pass.
  add_test(NAME window.overlay_screenshot_opaque
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" sh -c "rm -f \"$2/overlay.png\" && \"$0\" --size 320x240 --time 1 --paused --frames 5 --validate --screenshot-with-overlay \"$2/overlay.png\" && \"$1\" \"$2/overlay.png\""
    $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_opaque> ${out})
  set_tests_properties(window.overlay_screenshot_opaque PROPERTIES
    LABELS window ENVIRONMENT "${render_env}" RESOURCE_LOCK xvfb TIMEOUT 120)
endif()

# The static-layer cache at the CLI: a sequence over the whole loop rendered with and without
# --no-static-cache (4x MSAA, validated) decodes to the same bytes frame for frame.
add_executable(qs_png_same png_same.cpp)
target_link_libraries(qs_png_same PRIVATE qs_defaults qs_assets)
add_test(NAME render.no_static_cache_same_bytes
  COMMAND sh -c "rm -rf \"$2/cache\" \"$2/nocache\" && \"$0\" render --validate --msaa 4 --size 160x120 --frames 0:480:60 --out \"$2/cache\" && \"$0\" render --validate --no-static-cache --msaa 4 --size 160x120 --frames 0:480:60 --out \"$2/nocache\" && cd \"$2\" && \"$1\" $(for i in 0000 0060 0120 0180 0240 0300 0360 0420; do echo cache/frame_$i.png nocache/frame_$i.png; done)"
  $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_same> ${out})
set_tests_properties(render.no_static_cache_same_bytes PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 120)
# `bench --json`: every case, every round, the ratios as documented (checked by the script), validated.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME render.bench_json
  COMMAND sh -c "\"$0\" bench --validate --json --rounds 2 --frames 3 --warmup 1 --size 64x48 >\"$2/bench.json\" && \"$1\" \"$3\" 2 3 <\"$2/bench.json\""
  $<TARGET_FILE:quatskull> ${Python3_EXECUTABLE} ${out} ${CMAKE_CURRENT_SOURCE_DIR}/bench_json_check.py)
set_tests_properties(render.bench_json PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 120)
# Videos and contact sheets at the command line, checked with Debian's ffprobe/ffmpeg (tools/setup-deps.sh).
find_program(FFPROBE ffprobe REQUIRED)
add_test(NAME render.video_cli
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/video_cli_test.py $<TARGET_FILE:quatskull>)
set_tests_properties(render.video_cli PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 300)
# The compare grid (render --compare) as a validated sequence: every frame through the static-layer cache
# (the cells' static objects drawn once, the six skulls on a copy) has the bytes of the one-pass frame
# (--no-static-cache), 4x MSAA; and a second run gives the same bytes (deterministic, labels included).
add_test(NAME render.compare_sequence_cache_same_bytes
  COMMAND sh -c "rm -rf \"$2/cmp_cache\" \"$2/cmp_nocache\" \"$2/cmp_again\" && \"$0\" render --validate --msaa 4 --size 320x240 --compare slerp,nlerp,lerp,euler,matrix,squad --frames 0:480:80 --out \"$2/cmp_cache\" && \"$0\" render --validate --no-static-cache --msaa 4 --size 320x240 --compare slerp,nlerp,lerp,euler,matrix,squad --frames 0:480:80 --out \"$2/cmp_nocache\" && \"$0\" render --msaa 4 --size 320x240 --validate --compare slerp,nlerp,lerp,euler,matrix,squad --frames 0:480:80 --out \"$2/cmp_again\" && cd \"$2\" && \"$1\" $(for i in 0000 0080 0160 0240 0320 0400; do echo cmp_cache/frame_$i.png cmp_nocache/frame_$i.png cmp_cache/frame_$i.png cmp_again/frame_$i.png; done)"
  $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_same> ${out})
set_tests_properties(render.compare_sequence_cache_same_bytes PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 180)
# --compare-skin (issue 22): without a --model or with --compare a usage error, with a model that has no
# skin bad input naming --model; validated, one frame and a short sequence exit 0.
set(twist ${PROJECT_SOURCE_DIR}/assets/models/twist_rig.glb)
qs_render_exit(compare_skin_no_model_exit2 2 "${render_env}" render --compare-skin --out ${out}/cs.png)
qs_render_exit(compare_skin_with_compare_exit2 2 "${render_env}" render --compare-skin --compare slerp,nlerp --model ${twist} --out ${out}/cs.png)
add_test(NAME render.compare_skin_unskinned_model_exit1
  COMMAND sh -c "msg=$(\"$0\" render --compare-skin --model \"$1\" --out \"$2\" 2>&1); rc=$?; echo \"$msg\"; test $rc -eq 1 && echo \"$msg\" | grep -q -- '--model .*skull.glb: has no skinned mesh'"
  $<TARGET_FILE:quatskull> ${PROJECT_SOURCE_DIR}/assets/models/skull.glb ${out}/cs.png)
set_tests_properties(render.compare_skin_unskinned_model_exit1 PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 60)
qs_render_exit(window_compare_skin_no_model_exit2 2 "${render_env}" --compare-skin --frames 1)
qs_render_exit(compare_skin_validated_exit0 0 "${render_env}" render --validate --compare-skin --model ${twist} --time 5.04 --size 320x482 --out ${out}/cs_ok.png)
qs_render_exit(compare_skin_sheet_validated_exit0 0 "${render_env}" render --validate --msaa 4 --compare-skin --model ${twist} --frames 0:96:48 --size 160x242 --contact-sheet ${out}/cs_sheet.png)
# The window's L: the twist rig in the single view, L pressed at frame 2 through the script hook; the last
# frame (--screenshot, labels stamped as render does) has the bytes of `render --compare-skin`.
if(XVFB_RUN)
  add_test(NAME window.compare_skin_key_same_bytes
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" sh -c "rm -f \"$2/cs_win.png\" \"$2/cs_render.png\" && \"$0\" --model \"$3\" --size 320x482 --time 5.04 --paused --frames 6 --script-window 2:key=L --validate --screenshot \"$2/cs_win.png\" && \"$0\" render --model \"$3\" --compare-skin --size 320x482 --time 5.04 --validate --out \"$2/cs_render.png\" && \"$1\" \"$2/cs_win.png\" \"$2/cs_render.png\""
    $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_same> ${out} ${twist})
  set_tests_properties(window.compare_skin_key_same_bytes PROPERTIES
    LABELS window ENVIRONMENT "${render_env}" RESOURCE_LOCK xvfb TIMEOUT 120)
endif()
# A rigid tree under DQS: each joint's dual quaternion is its exact rigid motion, the same picture as LBS.
add_test(NAME render.tree_dqs_same_bytes_as_lbs
  COMMAND sh -c "\"$0\" render --validate --model \"$3\" --animation all --skin lbs --size 320x240 --time 5.5 --out \"$2/tree_lbs.png\" && \"$0\" render --validate --model \"$3\" --animation all --skin dqs --size 320x240 --time 5.5 --out \"$2/tree_dqs.png\" && \"$1\" \"$2/tree_lbs.png\" \"$2/tree_dqs.png\""
  $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_same> ${out} ${PROJECT_SOURCE_DIR}/tests/gltf/data/hier.glb)
set_tests_properties(render.tree_dqs_same_bytes_as_lbs PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 120)
# An .m3d --keyframes is the model, as in `pose` (its clips on its own skeleton, the default clip placing
# it): the bytes of the same file given as --model; with another --model it is refused (exit 1).
add_test(NAME render.m3d_keyframes_is_the_model
  COMMAND sh -c "\"$0\" render --keyframes \"$3\" --animation Take1 --time 5.04 --size 160x120 --out \"$2/m3d_kf.png\" && \"$0\" render --model \"$3\" --animation Take1 --time 5.04 --size 160x120 --out \"$2/m3d_model.png\" && \"$1\" \"$2/m3d_kf.png\" \"$2/m3d_model.png\""
  $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_same> ${out} ${PROJECT_SOURCE_DIR}/tests/data/m3d/three_bone.m3d)
set_tests_properties(render.m3d_keyframes_is_the_model PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 120)
qs_render_exit(m3d_keyframes_other_model_exit1 1 "${render_env}" render --keyframes ${PROJECT_SOURCE_DIR}/tests/data/m3d/three_bone.m3d --model ${PROJECT_SOURCE_DIR}/assets/models/twist_rig.glb --out ${out}/m3d_other.png)
# The bundled twist clip brings its rig without --model: the bytes of the rig given by hand.
add_test(NAME render.twist_clip_brings_the_rig
  COMMAND sh -c "\"$0\" render --keyframes twist --time 1 --size 320x240 --out \"$2/tw_name.png\" && \"$0\" render --model \"$3/models/twist_rig.glb\" --keyframes \"$3/animations/twist.json\" --time 1 --size 320x240 --out \"$2/tw_hand.png\" && \"$1\" \"$2/tw_name.png\" \"$2/tw_hand.png\""
  $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_same> ${out} ${PROJECT_SOURCE_DIR}/assets)
set_tests_properties(render.twist_clip_brings_the_rig PROPERTIES LABELS render ENVIRONMENT "${render_env}" TIMEOUT 120)
# The window's K (issue 22): the twist rig started with LBS, K pressed at frame 2 through the script hook;
# the window's last frame (--screenshot, the scene only) has the bytes of `render --skin dqs` at that time.
if(XVFB_RUN)
  add_test(NAME window.skin_key_dqs_same_bytes
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" sh -c "rm -f \"$2/skin_win.png\" \"$2/skin_dqs.png\" && \"$0\" --model \"$3\" --size 320x240 --time 5.04 --paused --frames 6 --script-window 2:key=K --validate --screenshot \"$2/skin_win.png\" && \"$0\" render --model \"$3\" --skin dqs --size 320x240 --time 5.04 --validate --out \"$2/skin_dqs.png\" && \"$1\" \"$2/skin_win.png\" \"$2/skin_dqs.png\""
    $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_same> ${out} ${PROJECT_SOURCE_DIR}/assets/models/twist_rig.glb)
  set_tests_properties(window.skin_key_dqs_same_bytes PROPERTIES
    LABELS window ENVIRONMENT "${render_env}" RESOURCE_LOCK xvfb TIMEOUT 120)
  # The Clips menu's twist clip brings the twist rig (issue 22): the skull window opens it through the
  # script hook at frame 2 and presses K at 5 (the last frame: `render --keyframes twist --skin dqs`, and
  # the report names the rig); a second run turns L on with the rig, then goes back to the skull (its
  # bytes at t = 0, L's grid gone with the skin).
  add_test(NAME window.twist_clip_brings_the_rig
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" sh -c "cd \"$2\" && rm -f tw_win.png tw_render.png tw_back.png tw_skull.png tw.json && \"$0\" --size 320x240 --paused --frames 8 --script-window 2:clip=twist,5:key=K --validate --screenshot tw_win.png --report tw.json && \"$0\" render --keyframes twist --skin dqs --size 320x240 --time 0 --validate --out tw_render.png && \"$1\" tw_win.png tw_render.png && grep -q '\"model\": \".*twist_rig.glb\"' tw.json && \"$0\" --size 320x240 --paused --frames 8 --script-window 2:clip=twist,3:key=L,5:clip=skull --validate --screenshot tw_back.png --report tw_back.json && \"$0\" render --size 320x240 --time 0 --validate --out tw_skull.png && \"$1\" tw_back.png tw_skull.png && grep -q '\"methods\": \\[\\]' tw_back.json"
    $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_same> ${out})
  set_tests_properties(window.twist_clip_brings_the_rig PROPERTIES
    LABELS window ENVIRONMENT "${render_env}" RESOURCE_LOCK xvfb TIMEOUT 180)
  # A glTF --keyframes file's --animation stays with that file: opening the twist clip from the window
  # still brings the twist rig (it used to be refused for having no animation of that name).
  add_test(NAME window.clip_drops_the_keyframes_animation
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" sh -c "cd \"$1\" && rm -f tw_anim.json && \"$0\" --keyframes \"$2\" --animation child_action --size 320x240 --paused --frames 6 --script-window 2:clip=twist --report tw_anim.json && grep -q '\"model\": \".*twist_rig.glb\"' tw_anim.json"
    $<TARGET_FILE:quatskull> ${out} ${PROJECT_SOURCE_DIR}/tests/gltf/data/hier.glb)
  set_tests_properties(window.clip_drops_the_keyframes_animation PROPERTIES
    LABELS window ENVIRONMENT "${render_env}" RESOURCE_LOCK xvfb TIMEOUT 120)
  # The window plays a glTF node tree (issue 22): hier.glb with every animation at once, paused at two
  # times; each last frame (--screenshot) has the bytes of `render` at that time (render_scene_tree_tests
  # checks that picture's cubes).
  add_test(NAME window.tree_same_bytes_as_render
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" sh -c "for t in 5.04 5.7; do rm -f \"$2/tree_win_$t.png\" \"$2/tree_render_$t.png\" && \"$0\" --model \"$3\" --animation all --size 320x240 --time $t --paused --frames 4 --validate --screenshot \"$2/tree_win_$t.png\" && \"$0\" render --model \"$3\" --animation all --size 320x240 --time $t --validate --out \"$2/tree_render_$t.png\" && \"$1\" \"$2/tree_win_$t.png\" \"$2/tree_render_$t.png\" || exit 1; done"
    $<TARGET_FILE:quatskull> $<TARGET_FILE:qs_png_same> ${out} ${PROJECT_SOURCE_DIR}/tests/gltf/data/hier.glb)
  set_tests_properties(window.tree_same_bytes_as_render PROPERTIES
    LABELS window ENVIRONMENT "${render_env}" RESOURCE_LOCK xvfb TIMEOUT 120)
  # A --model's mistyped --animation is refused before the window opens (exit 1), naming what it has.
  add_test(NAME window.model_animation_typo_exit1
    COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24" sh -c "msg=$(\"$0\" --model \"$1\" --animation walk --frames 2 2>&1); rc=$?; echo \"$msg\"; test $rc -eq 1 && echo \"$msg\" | grep -q \"hier.glb: animation 'walk': not in the file (it has: parent_action, child_action)\""
    $<TARGET_FILE:quatskull> ${PROJECT_SOURCE_DIR}/tests/gltf/data/hier.glb)
  set_tests_properties(window.model_animation_typo_exit1 PROPERTIES
    LABELS window ENVIRONMENT "${render_env}" RESOURCE_LOCK xvfb TIMEOUT 60)
endif()
