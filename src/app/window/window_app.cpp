// The window's loop: one WindowApp per run ties the pieces together, each with one job: the script hook
// (ScriptRunner), the keys (apply_key), the keyframes file and its edits (EditorSession), frame numbers
// (FrameStats), captures (CaptureController, screenshots.h), minimised episodes (MinimisedTracker), the
// status log (StatusLog), whether to draw at all (IdleGate) and everything on the GPU (WindowGpu). What is
// left here is the order of a frame and the run report's snapshots.
#include "app/window/window_app.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <vector>

#include <imgui.h>

#include "anim/compare.h"
#include "app/core/bundled_clips.h"
#include "app/core/camera.h"
#include "app/core/capture_controller.h"
#include "app/core/clip_menu.h"
#include "app/core/compare_layout.h"
#include "app/core/compare_options.h"
#include "app/core/editor_session.h"
#include "app/core/exit_codes.h"
#include "app/core/frame_stats.h"
#include "app/core/gpu_run.h"
#include "app/core/idle_gate.h"
#include "app/core/key_actions.h"
#include "app/core/lab_curves.h"
#include "app/core/live_keyframes.h"
#include "app/core/minimised_tracker.h"
#include "app/core/paths.h"
#include "app/core/scene_assets.h"
#include "app/core/script_runner.h"
#include "app/core/status_log.h"
#include "app/core/window_report.h"
#include "app/core/window_script.h"
#include "app/core/window_state.h"
#include "app/window/glfw_window.h"
#include "app/window/overlay.h"
#include "app/window/overlay_lab.h"
#include "app/window/overlay_panels.h"
#include "app/window/overlay_prompt.h"
#include "app/window/screenshots.h"
#include "app/window/script_target.h"
#include "app/window/window_gpu.h"
#include "media/png_writer.h"
#include "render/compare_grid.h"

namespace qs::app {

namespace {

volatile std::sig_atomic_t g_stop = 0;  // SIGINT / SIGTERM: finish the frame, exit normally
void on_signal(int) {
  g_stop = 1;
}
// The longest the loop blocks in GLFW while it has nothing to draw. A signal does not wake
// glfwWaitEvents (GLFW retries on EINTR, and another thread may take the signal), so without a bound
// SIGTERM / SIGINT would go unnoticed until the next X event.
constexpr double kMaxEventWait = 0.25;  // seconds
constexpr double kTitleInterval = 0.5;  // seconds between window title updates

class WindowApp {
 public:
  WindowApp(const WindowOptions& o, gpu::Context& ctx, GlfwWindow& win, SceneAssets& assets,
            LiveKeyframes& keys, WindowReport& report);

  // The frame loop; returns the exit code (0) after Esc / close / a signal / --frames.
  int run();

 private:
  enum class SurfaceState { kDraw, kMinimised, kNotReady, kQuit };  // what prepare_surface found

  SurfaceState prepare_surface();
  bool wait_while_minimised();  // true: minimised this iteration (nothing rendered)
  void recreate_swapchain();
  bool frame(double dt);  // true: that was the last frame
  bool poll_keyframes();  // the watcher and Reload: true when the clip, the conflict or the status changed
  bool idle(bool content_changed);  // true: nothing changes; waited for events instead of drawing
  void fill_idle();
  void handle_keys();
  void follow_clip_model();  // after the Clips menu or the script's clip=: the scene of that clip's model
  void apply_msaa_request();
  render::Camera update_camera(double dt);
  void capture(const CaptureRequest& request);
  void update_stats(double dt);
  void update_title();
  void build_overlay(const render::Camera& cam);
  void report_frame(bool drawn, bool trilinear);
  void report_stats();
  void snapshot();  // the report so far, for tests that wait on it (no-op without --report)
  void finish();

  const WindowOptions& o_;
  gpu::Context& ctx_;
  GlfwWindow& win_;
  WindowReport& report_;
  EditorSession editor_;
  ScriptRunner script_;
  CaptureController captures_;
  render::Camera base_camera_;
  CameraController camera_;
  WindowState state_;
  WindowScriptTarget script_target_{win_, state_};  // what the script's steps act on
  WindowStats stats_;
  FrameStats frame_stats_;
  MinimisedTracker minimised_;
  StatusLog status_log_;
  LabCurvesCache lab_;
  CompareLayout layout_;                      // compare mode's grid and panel column in this frame
  std::vector<glm::mat4> cell_worlds_;        // this frame's compare cells
  std::vector<render::SkinMode> cell_skins_;  // their skinnings with L (--compare-skin), else empty
  bool up_reported_ = false;                  // the report says the first frame was presented
  IdleGate idle_;
  bool camera_moved_ = false;  // the last drawn frame's camera differed from the one before
  std::uint64_t drawn_generation_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double title_time_ = 0.0;
  bool title_idle_ = false;           // the title says "idle"
  std::shared_ptr<SkinPlayer> skin_;  // a skinned --model's animation (null: the skull)
  std::string model_;                 // the model drawn: --model, a bundled clip's, or "" (the skull)
  media::PngWriter png_;  // before gpu_: the GPU side's last captures are pushed here as it finishes
  WindowGpu gpu_;
};

WindowApp::WindowApp(const WindowOptions& o, gpu::Context& ctx, GlfwWindow& win, SceneAssets& assets,
                     LiveKeyframes& keys, WindowReport& report)
    : o_(o),
      ctx_(ctx),
      win_(win),
      report_(report),
      editor_(keys),
      script_(parse_script(o.script)),
      captures_(o.frames, o.screenshot, o.screenshot_with_overlay),
      base_camera_(assets.scene.camera),
      // --quit-after counts presented frames: a paused run would never reach its count idling.
      idle_(!o.no_idle && o.frames == 0),
      drawn_generation_(keys.generation()),
      skin_(assets.skin),
      model_(scene_model(o.scene)),
      gpu_(ctx, win, assets, renderer_options(o.scene), !o.no_vsync) {
  state_.msaa = o.scene.msaa;
  state_.has_skin = skin_ != nullptr;
  state_.skin_dqs = assets.skin_mode == render::SkinMode::kDqs;
  follow_clip(state_, keys.clip());
  state_.clock.restart();
  if (o.time_given) state_.clock.seek(o.time);
  state_.clock.set_paused(o.paused);
  state_.show_panels = !o.no_overlay;
  state_.interactive = !o.no_interactive;
  if (!o.compare.empty()) {
    state_.compare = state_.compare_changed = true;
    state_.compare_methods = parse_method_list(o.compare);
  }
  state_.compare_skin = o.compare_skin && state_.has_skin;
  report_.static_cache = !o.scene.no_static_cache;
}

void WindowApp::handle_keys() {
  for (Key k : win_.take_key_presses()) apply_key(k, state_, camera_);
  if (open_requested_clip(editor_.keys(), state_)) follow_clip_model();
}

void WindowApp::follow_clip_model() {
  SceneCliOptions so = options_for_clip(o_.scene, editor_.keys().path().string());
  so.model = scene_model(so);
  if (so.model == model_) return;
  std::string error;
  if (!gpu_.load_scene(ctx_, so, state_.msaa, skin_, error)) {
    state_.status = "the clip's model is not loaded: " + error;
    return;
  }
  state_.has_skin = skin_ != nullptr;
  if (!state_.has_skin) state_.compare_skin = state_.skin_dqs = false;  // L's grid needs a skin
  model_ = so.model;
}

void WindowApp::apply_msaa_request() {
  if (!state_.want_msaa_change) return;
  state_.want_msaa_change = false;
  state_.msaa = state_.msaa > 1 ? 1 : 4;
  render::Renderer& r = gpu_.renderer();
  r.reconfigure(gpu_.target(), r.extent(), state_.msaa);
  const auto samples = static_cast<std::uint32_t>(r.samples());
  state_.status = "MSAA " + std::to_string(samples) + "x";
  if (samples != state_.msaa) state_.status += " (4x is not supported by this device)";
  report_.msaa_changes.push_back({state_.msaa, samples});
}

render::Camera WindowApp::update_camera(double dt) {
  camera_.move(win_.take_held_movement());
  // The drag, and the script's move= (it walks forward by frame time); held keys moved the camera above.
  CameraInput in;
  in.forward = script_.moving(gpu_.target().presented());
  win_.take_drag(in.drag_dx, in.drag_dy);
  camera_.update(in, static_cast<float>(dt));
  render::Camera cam = base_camera_;
  cam.eye = camera_.position();
  cam.look = camera_.look();
  cam.up = camera_.up();
  return cam;
}

void WindowApp::capture(const CaptureRequest& request) {
  gpu_.target().capture_next(screenshot_capture(request, compare_cell_labels(state_), layout_.grid, png_,
                                                report_, request.user ? &state_.status : nullptr),
                             request.overlay);
}

void WindowApp::update_stats(double dt) {
  frame_stats_.add_interval(dt);
  stats_.fps = frame_stats_.fps();
  stats_.frame_ms = frame_stats_.frame_ms();
  stats_.last_frame_ms = frame_stats_.last_ms();
  stats_.idle = idle_.settling();
  gpu_.fill_stats(stats_);
}

void WindowApp::update_title() {
  const double now = GlfwWindow::time();
  // A settling frame is one of the last drawn before idling: "idle" goes up now, not an interval later
  // (the way back to a rate waits for the interval, so input between idle spells does not flicker it).
  const bool going_idle = stats_.idle && !title_idle_;
  if (now - title_time_ <= kTitleInterval && !going_idle) return;
  title_time_ = now;
  title_idle_ = stats_.idle;
  win_.set_title(window_title(stats_));
}

void WindowApp::build_overlay(const render::Camera& cam) {
  Overlay& overlay = gpu_.overlay();
  overlay.begin_frame(win_.take_key_taps());
  close_popups_if_asked(state_);
  const VkExtent2D e = gpu_.renderer().extent();
  LiveKeyframes& keys = editor_.keys();
  // LBS | DQS has no lab panel: its cells take the whole window, the panels float over them.
  layout_ = compare_layout(e.width, e.height, state_.show_panels && !state_.compare_skin);
  if (const std::vector<render::CellLabel> labels = compare_cell_labels(state_); !labels.empty()) {
    // Where the renderer puts the cells (the motion path is not drawn: it belongs to one full view).
    draw_cell_labels(render::grid_layout(layout_.grid, labels.size()), labels);
  } else if (state_.show_path) {
    const glm::mat4 vp =
        render::projection_matrix(cam, float(e.width) / float(e.height)) * render::view_matrix(cam);
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    draw_motion_path(keys.clip(), state_.clock.time(), vp, size.x, size.y);
  }
  if (state_.show_panels) {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    report_.overlay_viewport = {static_cast<std::uint32_t>(size.x), static_cast<std::uint32_t>(size.y)};
    report_.panels.clear();
    const LabCurves* lab = state_.compare ? &lab_.get(keys.clip(), keys.generation()) : nullptr;
    for (const PanelRect& p : draw_panels(state_, keys, editor_.watcher(), stats_, lab, layout_.column))
      report_.panels.push_back({p.name, p.x, p.y, p.width, p.height});
  }
  draw_quit_prompt(state_);  // with the panels hidden too
  overlay.end_frame();
  status_log_.update(state_.status, keys.error());
  win_.set_ui_capture(overlay.wants_mouse(), overlay.wants_keyboard(), ImGui::GetIO().WantTextInput);
}

// What the frame just drawn adds to the report: its scene path, the compare grid, the first frame up.
void WindowApp::report_frame(bool drawn, bool trilinear) {
  if (drawn) frame_stats_.count_scene_frame(gpu_.renderer().last_path(), trilinear);
  report_.compare_methods.clear();
  // The cells' labels: the methods' names, or "LBS" and "DQS".
  for (const render::CellLabel& l : compare_cell_labels(state_)) report_.compare_methods.emplace_back(l.text);
  report_.compare_cells = gpu_.renderer().last_cells();
  report_layout(report_, report_.compare_cells > 0 ? layout_.grid : render::CellRect{},
                report_.compare_methods.size(), state_.show_panels);
  if (!up_reported_ && gpu_.target().presented() > 0) {
    up_reported_ = true;
    fill_idle();
    report_.idle.first_frame_cpu_seconds = report_.idle.cpu_seconds;
    report_.idle.first_frame_wall_seconds = report_.idle.wall_seconds;
    snapshot();  // the window is up
  }
}

void WindowApp::report_stats() {
  report_.interactive = state_.interactive;
  report_.frame_time = frame_stats_.times().all();
  report_.frame_time_still = frame_stats_.times().still();
  report_.frame_time_moving = frame_stats_.times().moving();
  report_.scene_frames = frame_stats_.scene_frames();
  report_clip(report_, editor_.keys());
  report_.clip.model = model_;
  fill_idle();
  editor_.report(state_, report_);
}

void WindowApp::fill_idle() {
  app::fill_idle(report_, idle_.skipped(), start_);
}

void WindowApp::snapshot() {
  if (o_.report.empty()) return;
  report_stats();
  report_.frames_presented = gpu_.target().presented();
  report_.animation_time = state_.clock.time();
  if (o_.gpu.validate) report_.validation_messages = ctx_.validation_counter()->load();
  const gpu::AllocatorStats m = ctx_.allocator().stats();
  report_.memory = {m.blocks, m.dedicated_blocks, m.block_bytes, m.allocations, m.allocated_bytes};
  write_report(o_.report, report_);
}

bool WindowApp::wait_while_minimised() {
  const VkExtent2D fb = win_.framebuffer_size();
  const bool minimised = win_.iconified() || fb.width == 0 || fb.height == 0 || script_.holds_minimised();
  if (minimised_.update(minimised, report_)) snapshot();
  if (!minimised) return false;
  minimised_.count_wait(report_);
  frame_stats_.restart_rate();  // no rate from before the wait is shown after it
  // Blocks: no frames, almost no CPU while minimised (0: the script's iconify= just ended).
  const double wait = script_.minimised_wait(std::chrono::steady_clock::now(), kMaxEventWait, script_target_);
  if (wait > 0.0) GlfwWindow::wait_events(wait);
  return true;
}

void WindowApp::recreate_swapchain() {
  if (const std::optional<VkExtent2D> e = gpu_.recreate(win_.framebuffer_size(), state_.msaa))
    report_.swapchain_recreations.push_back({e->width, e->height});
}

WindowApp::SurfaceState WindowApp::prepare_surface() {
  if (wait_while_minimised()) return state_.want_quit ? SurfaceState::kQuit : SurfaceState::kMinimised;
  if (win_.take_resized() || gpu_.needs_recreate()) {
    recreate_swapchain();
    if (!gpu_.swapchain().valid()) {  // the surface is 0x0 although GLFW does not say minimised
      if (state_.want_quit) return SurfaceState::kQuit;
      GlfwWindow::wait_events(kMaxEventWait);  // not a busy loop of device-idle + recreate
      return SurfaceState::kNotReady;
    }
  }
  return SurfaceState::kDraw;
}

bool WindowApp::frame(double dt) {
  handle_keys();
  editor_.act(state_);  // undo, redo, save, the prompt's Save, the script's edits
  apply_msaa_request();
  editor_.follow_clip(state_);
  const render::Camera cam = update_camera(dt);
  state_.clock.advance(dt);
  update_stats(dt);
  build_overlay(cam);  // its panels may seek the clock or edit the clip: sample after it

  const bool quitting = state_.want_quit;
  render::WindowTarget& target = gpu_.target();
  if (const auto request = captures_.before_frame(target.presented(), quitting, state_.want_screenshot))
    capture(*request);
  const float t = state_.clock.time();
  const bool moving = frame_stats_.track_camera(cam, dt);
  camera_moved_ = moving;
  drawn_generation_ = editor_.keys().generation();
  const bool trilinear = state_.interactive && moving;
  stats_.trilinear = trilinear;
  const glm::mat4 world = editor_.keys().world(t);  // sampled once: the single view and L's cells
  compare_cell_worlds(state_, editor_.keys().clip(), world, t, cell_worlds_, cell_skins_);
  const render::FrameInput fi{.time = t,
                              .skull_world = world,
                              .tag = target.presented(),
                              .camera = &cam,
                              .trilinear = trilinear,
                              .cells = cell_worlds_,
                              .grid_area = layout_.grid,
                              .palette = skin_ ? skin_->palette(t) : std::span<const glm::mat4>{},
                              .skin = state_.skin_dqs ? render::SkinMode::kDqs : render::SkinMode::kLbs,
                              .cell_skins = cell_skins_};
  report_frame(gpu_.renderer().render_frame(target, fi), trilinear);

  const bool done = captures_.run_over(target.presented(), quitting);
  const auto overlay_shot = done ? captures_.after_last_frame() : std::nullopt;
  if (overlay_shot) {
    capture(*overlay_shot);
    build_overlay(cam);  // the same widgets again, for the overlay screenshot
    gpu_.renderer().render_frame(target, fi);
  }
  return done;
}

void WindowApp::finish() {
  render::Renderer& r = gpu_.renderer();
  r.finish(gpu_.target());
  png_.finish();
  minimised_.finish(report_);                    // quit while minimised
  request_quit(state_, ExitReason::kQuitAfter);  // no effect unless --quit-after's count ended the run
  report_stats();
  report_.frames_presented = gpu_.target().presented();
  report_.animation_time = state_.clock.time();
  report_.final_size = {r.extent().width, r.extent().height};
  const LiveKeyframes& keys = editor_.keys();
  std::fprintf(stderr,
               "window: exit after %llu frames, animation time %.3f s, %llu swapchain recreations, "
               "%llu reloads, %llu rejected, final size %ux%u\n",
               static_cast<unsigned long long>(gpu_.target().presented()),
               static_cast<double>(state_.clock.time()),
               static_cast<unsigned long long>(gpu_.swapchain().recreations()),
               static_cast<unsigned long long>(keys.reloads()),
               static_cast<unsigned long long>(keys.rejected()), r.extent().width, r.extent().height);
}

bool WindowApp::poll_keyframes() {
  const bool conflict = state_.disk_conflict;
  const std::string status = state_.status;
  const bool attempt = editor_.poll(state_, gpu_.target().presented(), report_);
  if (attempt) snapshot();
  return attempt || conflict != state_.disk_conflict || status != state_.status ||
         editor_.keys().generation() != drawn_generation_;
}

bool WindowApp::idle(bool content_changed) {
  const std::uint64_t presented = gpu_.target().presented();
  const IdleFacts f{.clock_running = !state_.clock.paused(),
                    .camera_moving = camera_moved_ || win_.holding_movement() || script_.moving(presented),
                    .input = win_.take_any_event(),
                    .ui_animating = ImGui::GetIO().WantTextInput,
                    .content_changed = content_changed || state_.want_msaa_change || state_.want_reload ||
                                       editor_requests_pending(state_) || !state_.want_clip.empty(),
                    .capture_pending = state_.want_screenshot,
                    .script_pending = !script_.finished() || script_target_.keys_down(),
                    .quitting = state_.want_quit};
  if (idle_.should_draw(f)) return false;
  // Blocks until an event (answered by the next iteration's frame) or the bound, for the watcher,
  // a signal and --quit-after-seconds.
  GlfwWindow::wait_events(kMaxEventWait);
  return true;
}

int WindowApp::run() {
  double last = GlfwWindow::time();
  while (true) {
    GlfwWindow::poll_events();
    const bool closed = win_.should_close();
    if (closed) win_.cancel_close();  // the unsaved-edits prompt may keep the window open
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    request_quits(state_, closed, g_stop != 0,
                  o_.quit_after_seconds > 0.0 && elapsed >= o_.quit_after_seconds);
    script_target_.release_due(gpu_.target().presented());
    script_.run_due(gpu_.target().presented(), std::chrono::steady_clock::now(), script_target_);
    if (std::optional<std::string> clip = script_.take_clip()) state_.want_clip = *clip;
    const SurfaceState s = prepare_surface();
    if (s == SurfaceState::kQuit) break;  // closed or signalled with no frame to show
    if (s == SurfaceState::kMinimised)
      last = GlfwWindow::time();  // the animation does not jump by the time minimised
    if (s != SurfaceState::kDraw) continue;
    if (idle(poll_keyframes())) {
      last = GlfwWindow::time();    // the first frame after idling is not an interval of the wait
      frame_stats_.restart_rate();  // nor is the rate from before it the rate after it
      continue;
    }
    const double now = GlfwWindow::time();
    const double dt = now - last;
    last = now;
    if (frame(dt)) break;
    update_title();
  }
  finish();
  return kExitOk;
}

}  // namespace

int run_window(const WindowOptions& o) {
  if (o.gpu.list_devices) return run_with_gpu(o.gpu, nullptr);
  const std::string problem = display_problem();
  if (!problem.empty()) throw NoDisplayError(problem);
  parse_script(o.script);  // a bad test hook fails before anything opens
  SceneAssets assets = load_scene_assets(o.scene);
  require_skin_to_compare(o.compare_skin, scene_model(o.scene), assets.skin != nullptr);
  LiveKeyframes keys(keyframes_path(resolved_scene(o.scene).keyframes), std::move(assets.clip), stderr,
                     {o.scene.animation, o.scene.node});
  // Never the bundled file: edits of a bundled clip are saved to the user's copy of it.
  if (const std::optional<BundledClip> b = bundled_clip_of(keys.path())) keys.set_save_path(user_copy_of(*b));
  const VkExtent2D size = parse_size(o.scene.size);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  GlfwWindow win(static_cast<int>(size.width), static_cast<int>(size.height), "quatskull");
  WindowReport report;
  std::shared_ptr<const std::atomic<std::uint32_t>> counter;
  const int rc = run_with_gpu(o.gpu,
                              [&](gpu::Context& ctx) {
                                counter = ctx.validation_counter();
                                WindowApp app(o, ctx, win, assets, keys, report);
                                return app.run();
                              },
                              {.instance_extensions = GlfwWindow::instance_extensions(),
                               .device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME}});
  if (!o.report.empty()) {
    report.complete = true;
    report.exit_code = rc;
    report.minimised = false;
    if (o.gpu.validate) report.validation_messages = counter->load();  // destroy-time reports included
    write_report(o.report, report);
  }
  return rc;
}

}  // namespace qs::app
