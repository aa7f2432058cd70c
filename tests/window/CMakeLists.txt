# The window and the app core: pure-logic unit tests (camera, CLI checks, clip player, file watcher,
# keyframe editor and editor session, keys and controls, script runner, frame stats, capture decisions,
# minimised episodes and status log, run report) and, when the executable exists, window tests under
# Xvfb (not label unit: they need X and Vulkan).
add_executable(window_unit_tests camera_test.cpp capture_controller_test.cpp cli_options_test.cpp
  clip_player_test.cpp compare_mode_test.cpp editor_session_test.cpp frame_stats_test.cpp frame_times_test.cpp
  file_watcher_test.cpp idle_gate_test.cpp key_actions_test.cpp lab_test.cpp live_keyframes_test.cpp
  live_keyframes_undo_test.cpp quit_prompt_test.cpp undo_history_test.cpp
  live_keyframes_gltf_test.cpp quat_display_test.cpp script_runner_test.cpp window_controls_test.cpp
  window_events_test.cpp window_report_test.cpp)
target_link_libraries(window_unit_tests PRIVATE qs_defaults qs_app_core qs_test_support GTest::gtest_main)
# lab_test.cpp reads the bundled clips from the source tree (the test binary has no data_dir()).
target_compile_definitions(window_unit_tests PRIVATE QS_SOURCE_ASSETS="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(window_unit_tests PROPERTIES LABELS unit TIMEOUT 60)

# The window layer without a window: the overlay's widgets in a headless ImGui context (no GPU) and
# the GLFW key mapping (GLFW's header only: glfwInit is never called).
add_executable(window_overlay_tests glfw_keys_test.cpp overlay_panels_test.cpp)
target_link_libraries(window_overlay_tests PRIVATE qs_defaults qs_app_window qs_imgui qs_test_support glfw
                                                   GTest::gtest_main)
gtest_discover_tests(window_overlay_tests PROPERTIES LABELS unit TIMEOUT 60)

# Screenshot comparison with the golden suite's tolerance (its comparator, compiled here too so this
# suite also works when only "window" is configured).
if(TARGET qs_golden_compare)
  add_executable(qs_window_compare png_compare.cpp)
  target_link_libraries(qs_window_compare PRIVATE qs_defaults qs_golden_compare)
else()
  add_executable(qs_window_compare png_compare.cpp ${PROJECT_SOURCE_DIR}/tests/golden/compare.cpp)
  target_include_directories(qs_window_compare PRIVATE ${PROJECT_SOURCE_DIR}/tests/golden)
  target_link_libraries(qs_window_compare PRIVATE qs_defaults qs_assets)
endif()

# How much of the scene the overlay hides: pixels that differ between the two window screenshots.
add_executable(qs_overlay_coverage overlay_coverage.cpp)
target_link_libraries(qs_overlay_coverage PRIVATE qs_defaults qs_assets)

# Window tests (window_test.py): the real executable, asserted on through its --report JSON. Those
# that need a display run under a private Xvfb (xvfb-run -a), lavapipe pinned. Not label unit (they
# need X and Vulkan); serialised with a resource lock because xvfb-run -a can race for the same display
# number when started in parallel.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(XVFB_RUN xvfb-run)
if(TARGET quatskull)
  set(window_env VK_DRIVER_FILES=${QS_LVP_ICD} VK_ICD_FILENAMES=${QS_LVP_ICD})
  set(window_test ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/window_test.py $<TARGET_FILE:quatskull>
                  $<TARGET_FILE:qs_window_compare> ${CMAKE_CURRENT_BINARY_DIR}/window_test
                  $<TARGET_FILE:qs_overlay_coverage>)
  if(XVFB_RUN)
    set(xvfb ${XVFB_RUN} -a -s "-screen 0 1280x1024x24")
    add_test(NAME window.resize_minimise_msaa_screenshot COMMAND ${xvfb} ${window_test}
                                                                 ResizeMinimiseMsaaScreenshotTest)
    add_test(NAME window.hot_reload COMMAND ${xvfb} ${window_test} HotReloadTest)
    add_test(NAME window.quit_while_minimised COMMAND ${xvfb} ${window_test} QuitWhileMinimisedTest)
    add_test(NAME window.static_cache COMMAND ${xvfb} ${window_test} StaticCacheTest)
    add_test(NAME window.idle COMMAND ${xvfb} ${window_test} IdleTest)
    add_test(NAME window.editor COMMAND ${xvfb} ${window_test} EditorTest)
    add_test(NAME window.screenshot_folder COMMAND ${xvfb} ${window_test} ScreenshotFolderTest)
    # The overlay layout: a screen large enough for the 1600x900 window.
    add_test(NAME window.overlay_layout
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" ${window_test} OverlayLayoutTest)
    add_test(NAME window.gltf_hot_reload COMMAND ${xvfb} ${window_test} GltfHotReloadTest)
    # Compare mode (the interpolation lab); its 1600x900 layout check needs the larger screen too.
    add_test(NAME window.compare_mode
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1920x1080x24" ${window_test} CompareModeTest)
    set_tests_properties(window.resize_minimise_msaa_screenshot window.hot_reload window.quit_while_minimised
                         window.static_cache window.screenshot_folder window.overlay_layout
                         window.gltf_hot_reload window.compare_mode window.idle window.editor
                         PROPERTIES
                         LABELS window ENVIRONMENT "${window_env}" RESOURCE_LOCK xvfb TIMEOUT 180)
  endif()
  if(XVFB_RUN)
    # Eleven short runs, each a window start-up: slow on a loaded machine.
    set_tests_properties(window.editor PROPERTIES TIMEOUT 400)
  endif()
  add_test(NAME window.no_display COMMAND ${window_test} NoDisplayTest)
  set_tests_properties(window.no_display PROPERTIES LABELS window ENVIRONMENT "${window_env}" TIMEOUT 60)
endif()
