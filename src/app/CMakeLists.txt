# The app layer: one library (core) and two front ends (window, cli). Explicit source lists: a new file
# is added here on purpose, never picked up by accident.
#   qs_app_core    what both front ends and the tests share: paths, CLI options and checks, scene assets,
#                  run_with_gpu, the bench's cases (frame_bench), output checks; and the window's pieces
#                  that need no window (unit-tested in tests/window): camera, keys and their actions,
#                  playback state, script hook and its runner, live keyframes and the clip player, file
#                  watcher and editor session, frame stats, capture decisions, minimised episodes, status
#                  log, the run report. No GLFW.
#   qs_app_window  the GLFW window and its key mapping, the GPU side, screenshots, the loop and the ImGui
#                  overlay
#   quatskull      main.cpp (the one exception -> exit code mapping) and the sub-commands
add_library(qs_app_core STATIC
  core/camera.cpp
  core/capture_controller.cpp
  core/cli_options.cpp
  core/compare_options.cpp
  core/editor_session.cpp
  core/file_watcher.cpp
  core/frame_bench.cpp
  core/frame_stats.cpp
  core/frame_times.cpp
  core/gpu_run.cpp
  core/idle_gate.cpp
  core/key.cpp
  core/key_actions.cpp
  core/keyframes_source.cpp
  core/lab_curves.cpp
  core/live_keyframes.cpp
  core/minimised_tracker.cpp
  core/output_check.cpp
  core/paths.cpp
  core/quat_display.cpp
  core/scene_assets.cpp
  core/script_runner.cpp
  core/skin_player.cpp
  core/status_log.cpp
  core/window_report.cpp
  core/window_script.cpp
  core/window_state.cpp)
target_include_directories(qs_app_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(qs_app_core
  PUBLIC qs_anim qs_assets qs_base qs_gpu qs_io qs_media qs_render CLI11::CLI11
  PRIVATE qs_defaults qs_math)
target_compile_definitions(qs_app_core PRIVATE QS_DATA_DIR_NAME="${QS_DATA_DIR_NAME}")

add_library(qs_app_window STATIC
  window/glfw_keys.cpp
  window/glfw_window.cpp
  window/overlay.cpp
  window/overlay_lab.cpp
  window/overlay_panels.cpp
  window/overlay_path.cpp
  window/screenshots.cpp
  window/window_app.cpp
  window/window_gpu.cpp)
target_link_libraries(qs_app_window PUBLIC qs_app_core PRIVATE qs_defaults qs_imgui glfw)

add_executable(quatskull
  cli/cmd_bench.cpp
  cli/cmd_check.cpp
  cli/cmd_export.cpp
  cli/cmd_pose.cpp
  cli/pose_skinned.cpp
  cli/cmd_render.cpp
  cli/cmd_window.cpp
  cli/main.cpp
  cli/render_media.cpp
  cli/usage_hint.cpp)
target_link_libraries(quatskull PRIVATE qs_defaults qs_app_core qs_app_window)
target_compile_definitions(quatskull PRIVATE QS_VERSION="${PROJECT_VERSION}")
# The executable lives in build/bin so that ../share/quatskull is its data both in the build
# tree and after install.
set_target_properties(quatskull PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS quatskull RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
