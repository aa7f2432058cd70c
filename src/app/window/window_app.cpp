#include "app/window/window_app.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <memory>
#include <optional>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "anim/compare.h"
#include "app/core/camera.h"
#include "app/core/compare_options.h"
#include "app/core/exit_codes.h"
#include "app/core/file_watcher.h"
#include "app/core/frame_times.h"
#include "app/core/gpu_run.h"
#include "app/core/lab_curves.h"
#include "app/core/live_keyframes.h"
#include "app/core/paths.h"
#include "app/core/scene_assets.h"
#include "app/core/window_report.h"
#include "app/core/window_script.h"
#include "app/core/window_state.h"
#include "app/window/glfw_window.h"
#include "app/window/overlay.h"
#include "app/window/overlay_lab.h"
#include "app/window/overlay_panels.h"
#include "gpu/swapchain.h"
#include "render/compare_grid.h"
#include "render/png_writer.h"
#include "render/renderer.h"
#include "render/window_target.h"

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

// Owns the VkSurfaceKHR: destroyed after the swapchain, before the instance.
struct Surface {
  Surface(VkInstance i, VkSurfaceKHR s) : instance(i), surface(s) {}
  ~Surface() { vkDestroySurfaceKHR(instance, surface, nullptr); }
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;
  VkInstance instance;
  VkSurfaceKHR surface;
};

std::string screenshot_name() {
  static int n = 0;
  char buf[64];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "quatskull-%Y%m%d-%H%M%S", std::localtime(&t));
  return std::string(buf) + "-" + std::to_string(++n) + ".png";
}

// The capture path of `quatskull render`: the readback's RGBA rows (opaque as rendered), written as
// PNG (atomically) by the PNG worker thread.
render::WindowTarget::Capture png_capture(render::PngWriter& writer, std::string path, std::string* status) {
  return [&writer, path = std::move(path), status](const std::uint8_t* rgba, VkExtent2D e) {
    assets::Image img{e.width, e.height,
                      std::vector<std::uint8_t>(rgba, rgba + std::size_t(e.width) * e.height * 4)};
    writer.push(path, std::move(img));
    std::fprintf(stderr, "window: screenshot %s (%ux%u)\n", path.c_str(), e.width, e.height);
    if (status) *status = "saved " + path;
  };
}

// Whether the chosen device's queue can present to `surface`. Checked here, before gpu::Swapchain would
// fail with the same fact, so that the error can say which option helps (see NoPresentError). A query
// that fails is left to gpu::Swapchain, whose VK_CHECK reports the call.
const char* path_name(render::FramePath p) {
  switch (p) {
    case render::FramePath::kCached:
      return "cached";
    case render::FramePath::kRebuilt:
      return "redrawn";
    case render::FramePath::kDirect:
      return "not cached";
  }
  return "";
}

bool same_pose(const render::Camera& a, const render::Camera& b) {
  return a.eye == b.eye && a.look == b.look && a.up == b.up && a.fov_y == b.fov_y;
}

bool can_present(const gpu::Context& ctx, VkSurfaceKHR surface) {
  VkBool32 present = VK_FALSE;
  const VkResult r =
      vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical(), ctx.queue_family(), surface, &present);
  return r != VK_SUCCESS || present == VK_TRUE;
}

class WindowApp {
 public:
  WindowApp(const WindowOptions& o, gpu::Context& ctx, GlfwWindow& win, SceneAssets& assets,
            LiveKeyframes& keys, WindowReport& report);
  ~WindowApp();
  WindowApp(const WindowApp&) = delete;
  WindowApp& operator=(const WindowApp&) = delete;

  // The frame loop; returns the exit code (0) after Esc / close / a signal / --frames.
  int run();

 private:
  enum class SurfaceState { kDraw, kMinimised, kNotReady, kQuit };  // what prepare_surface found

  SurfaceState prepare_surface();
  bool frame(double dt);  // true: that was the last frame
  void finish();
  void handle_keys();
  void apply_msaa_request();
  void poll_keyframes();
  render::Camera update_camera(double dt);
  void request_captures(bool quitting);
  render::WindowTarget::Capture screenshot(const std::string& path, bool overlay, std::string* status);
  void run_script();
  bool wait_while_minimised();  // true: minimised this iteration (nothing rendered)
  void recreate_swapchain();
  void update_stats(double dt);
  void update_title();
  void build_overlay(const render::Camera& cam);
  void snapshot();  // the report so far, for tests that wait on it (no-op without --report)
  void report_frame_times();
  void count_scene_frame(bool trilinear);
  // Compare mode: the lab's curves for the playing clip (recomputed only when the clip changed) and the
  // cells' world matrices at `t`.
  const LabCurves& lab_curves();
  void compare_cells(float t);
  // Whether `cam` differs from the last frame's, and the interval `dt` logged for that last frame.
  bool track_camera(const render::Camera& cam, double dt);

  const WindowOptions& o_;
  gpu::Context& ctx_;
  GlfwWindow& win_;
  LiveKeyframes& keys_;
  WindowReport& report_;
  FileWatcher watcher_;
  render::Camera base_camera_;
  CameraController camera_;
  std::string logged_status_;  // the status message last written to stderr
  std::string logged_error_;   // the keyframes error last seen
  WindowState state_;
  WindowStats stats_;
  std::uint64_t generation_ = 0;
  std::vector<ScriptStep> script_;
  std::size_t script_next_ = 0;
  std::optional<std::chrono::steady_clock::time_point> script_minimised_until_;
  std::uint64_t script_move_until_ = 0;  // F:move=N: moving forward until this many frames were presented
  bool minimised_logged_ = false;
  std::uint64_t waits_ = 0;
  bool final_capture_requested_ = false;
  bool up_reported_ = false;                   // the report says the first frame was presented
  std::optional<render::Camera> last_camera_;  // the previous frame's, to tell a moving camera
  bool last_moved_ = false;
  FrameTimes frame_times_;
  render::PngWriter png_;
  LabCurves lab_;
  std::optional<std::uint64_t> lab_generation_;  // the clip generation lab_ was computed for
  std::vector<glm::mat4> cell_worlds_;           // this frame's compare cells

  std::optional<Surface> surface_;
  std::unique_ptr<gpu::Swapchain> swapchain_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::WindowTarget> target_;
  std::unique_ptr<Overlay> overlay_;

  double stat_time_ = 0.0;
  std::uint64_t stat_frames_ = 0;
  double title_time_ = 0.0;
};

WindowApp::WindowApp(const WindowOptions& o, gpu::Context& ctx, GlfwWindow& win, SceneAssets& assets,
                     LiveKeyframes& keys, WindowReport& report)
    : o_(o),
      ctx_(ctx),
      win_(win),
      keys_(keys),
      report_(report),
      watcher_(keys.path()),
      base_camera_(assets.scene.camera),
      script_(parse_script(o.script)) {
  surface_.emplace(ctx.instance(), win.create_surface(ctx.instance()));
  if (!can_present(ctx, surface_->surface))
    throw NoPresentError("the chosen Vulkan device (" + ctx.chosen().name +
                         ") cannot present to this window");
  swapchain_ = std::make_unique<gpu::Swapchain>(
      ctx, surface_->surface, win.framebuffer_size(),
      gpu::SwapchainOptions{.vsync = !o.no_vsync, .frames_in_flight = render::kFramesInFlight});
  std::fprintf(stderr, "window: swapchain %ux%u %s %s, %u images\n", swapchain_->extent().width,
               swapchain_->extent().height, gpu::format_name(swapchain_->format()).c_str(),
               gpu::present_mode_name(swapchain_->present_mode()), swapchain_->image_count());
  render::RendererOptions ro = renderer_options(o.scene);
  if (swapchain_->valid()) ro.extent = swapchain_->extent();
  state_.msaa = o.scene.msaa;
  renderer_ = std::make_unique<render::Renderer>(ctx, assets.scene, assets.textures, ro);
  target_ = std::make_unique<render::WindowTarget>(ctx, *swapchain_);
  overlay_ = std::make_unique<Overlay>(ctx, win.handle(), *swapchain_);
  target_->set_overlay([this](VkCommandBuffer cmd, std::uint32_t image) { overlay_->record(cmd, image); });

  follow_clip(state_, keys_.clip());
  state_.clock.restart();
  if (o.time_given) state_.clock.seek(o.time);
  state_.clock.set_paused(o.paused);
  state_.show_panels = !o.no_overlay;
  state_.interactive = !o.no_interactive;
  if (!o.compare.empty()) {
    state_.compare = state_.compare_changed = true;
    state_.compare_methods = parse_method_list(o.compare);
  }
  report_.static_cache = ro.static_cache;
  generation_ = keys_.generation();
}

WindowApp::~WindowApp() {
  // Everything that uses the device is idle and gone before the swapchain and the surface.
  if (renderer_ && target_) renderer_->finish(*target_);
  overlay_.reset();
  target_.reset();
  renderer_.reset();
  swapchain_.reset();
  surface_.reset();
}

void WindowApp::handle_keys() {
  for (int key : win_.take_key_presses()) {
    switch (key) {
      case GLFW_KEY_ESCAPE:
        state_.want_quit = true;
        break;
      case GLFW_KEY_SPACE:
        toggle_pause(state_);
        break;
      case GLFW_KEY_LEFT_BRACKET:
        change_speed(state_, 0.5);
        break;
      case GLFW_KEY_RIGHT_BRACKET:
        change_speed(state_, 2.0);
        break;
      case GLFW_KEY_LEFT:
        step(state_, -1);
        break;
      case GLFW_KEY_RIGHT:
        step(state_, +1);
        break;
      case GLFW_KEY_HOME:
        restart(state_);
        break;
      case GLFW_KEY_R:
        camera_.reset();
        break;
      case GLFW_KEY_C:
        toggle_compare(state_);
        break;
      case GLFW_KEY_F2:
        state_.want_msaa_change = true;
        break;
      case GLFW_KEY_F12:
        state_.want_screenshot = true;
        break;
      case GLFW_KEY_M:
        state_.show_path = !state_.show_path;
        break;
      case GLFW_KEY_I:
        toggle_interactive(state_);
        break;
      case GLFW_KEY_TAB:
        state_.show_panels = !state_.show_panels;
        break;
      default:
        break;
    }
  }
}

void WindowApp::run_script() {
  while (script_next_ < script_.size() &&
         target_->presented() >= std::uint64_t(script_[script_next_].frame)) {
    const ScriptStep& s = script_[script_next_++];
    switch (s.kind) {
      case ScriptStep::Kind::kResize:
        std::fprintf(stderr, "window: script: resize to %dx%d\n", s.width, s.height);
        glfwSetWindowSize(win_.handle(), s.width, s.height);
        break;
      case ScriptStep::Kind::kIconify:
        std::fprintf(stderr, "window: script: iconify for %d ms\n", s.milliseconds);
        glfwIconifyWindow(win_.handle());
        script_minimised_until_ =
            std::chrono::steady_clock::now() + std::chrono::milliseconds(s.milliseconds);
        break;
      case ScriptStep::Kind::kRestore:
        std::fprintf(stderr, "window: script: restore\n");
        glfwRestoreWindow(win_.handle());
        script_minimised_until_.reset();
        break;
      case ScriptStep::Kind::kKey:
        std::fprintf(stderr, "window: script: key %d\n", s.key);
        win_.inject_key(s.key);
        break;
      case ScriptStep::Kind::kMove:
        std::fprintf(stderr, "window: script: move forward for %d frames\n", s.frames);
        script_move_until_ = target_->presented() + std::uint64_t(s.frames);
        break;
    }
  }
}

bool WindowApp::wait_while_minimised() {
  const VkExtent2D fb = win_.framebuffer_size();
  const bool minimised = win_.iconified() || fb.width == 0 || fb.height == 0 || script_minimised_until_;
  if (!minimised) {
    if (minimised_logged_) {
      std::fprintf(stderr, "window: restored after %llu event waits\n",
                   static_cast<unsigned long long>(waits_));
      report_.minimised_episodes.push_back(waits_);
      report_.minimised = false;
      snapshot();
    }
    minimised_logged_ = false;
    return false;
  }
  if (!minimised_logged_) {
    std::fprintf(stderr, "window: minimised; waiting for events\n");
    minimised_logged_ = true;
    waits_ = 0;
    report_.minimised = true;
    snapshot();
  }
  ++waits_;
  ++report_.minimised_waits;
  if (script_minimised_until_) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= *script_minimised_until_) {
      script_minimised_until_.reset();
      glfwRestoreWindow(win_.handle());
      std::fprintf(stderr, "window: script: restore\n");
    } else {
      glfwWaitEventsTimeout(
          std::min(kMaxEventWait, std::chrono::duration<double>(*script_minimised_until_ - now).count()));
    }
  } else {
    glfwWaitEventsTimeout(kMaxEventWait);  // blocks: no frames, almost no CPU while minimised
  }
  return true;
}

void WindowApp::recreate_swapchain() {
  renderer_->finish(*target_);  // pending screenshots are written from the old buffers first
  if (!swapchain_->recreate(win_.framebuffer_size())) return;  // 0x0: try again after the next event
  target_->swapchain_changed();
  overlay_->swapchain_changed();
  renderer_->reconfigure(*target_, swapchain_->extent(), state_.msaa);
  const VkExtent2D e = swapchain_->extent();
  std::fprintf(stderr, "window: swapchain recreated %ux%u\n", e.width, e.height);
  report_.swapchain_recreations.push_back({e.width, e.height});
}

void WindowApp::update_stats(double dt) {
  stat_time_ += dt;
  ++stat_frames_;
  if (stat_time_ >= 0.5) {
    stats_.fps = double(stat_frames_) / stat_time_;
    stats_.frame_ms = 1000.0 * stat_time_ / double(stat_frames_);
    stat_time_ = 0.0;
    stat_frames_ = 0;
  }
  stats_.cpu_ms = renderer_->last_cpu_seconds() * 1000.0;
  stats_.width = renderer_->extent().width;
  stats_.height = renderer_->extent().height;
  stats_.msaa = static_cast<std::uint32_t>(renderer_->samples());
  stats_.present_mode = gpu::present_mode_name(swapchain_->present_mode());
  stats_.frames = target_->presented();
  stats_.recreations = swapchain_->recreations();
  stats_.scene_path = path_name(renderer_->last_path());
}

void WindowApp::update_title() {
  const double now = glfwGetTime();
  if (now - title_time_ <= 0.5) return;
  title_time_ = now;
  char title[96];
  std::snprintf(title, sizeof title, "quatskull - %.1f fps", stats_.fps);
  win_.set_title(title);
}

void WindowApp::build_overlay(const render::Camera& cam) {
  overlay_->begin_frame();
  const VkExtent2D e = renderer_->extent();
  if (state_.compare) {
    // Where the renderer puts the cells (the motion path is not drawn: it belongs to one full view).
    draw_cell_labels(render::grid_layout(e.width, e.height, state_.compare_methods.size()),
                     state_.compare_methods);
  } else if (state_.show_path) {
    const glm::mat4 vp =
        render::projection_matrix(cam, float(e.width) / float(e.height)) * render::view_matrix(cam);
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    draw_motion_path(keys_.clip(), state_.clock.time(), vp, size.x, size.y);
  }
  if (state_.show_panels) {
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    report_.overlay_viewport = {static_cast<std::uint32_t>(size.x), static_cast<std::uint32_t>(size.y)};
    report_.panels.clear();
    // The lab panel goes into the grid's empty cell (bottom right) when there is one.
    const render::GridLayout grid = render::grid_layout(e.width, e.height, state_.compare_methods.size());
    const bool lab_right = !grid.cells.empty() && grid.cells.size() < std::size_t{grid.columns} * grid.rows;
    for (const PanelRect& p :
         draw_panels(state_, keys_, watcher_, stats_, state_.compare ? &lab_curves() : nullptr, lab_right))
      report_.panels.push_back({p.name, p.x, p.y, p.width, p.height});
  }
  overlay_->end_frame();
  if (state_.status != logged_status_) {  // every status message also goes to the log
    logged_status_ = state_.status;
    if (!logged_status_.empty()) std::fprintf(stderr, "window: %s\n", logged_status_.c_str());
  }
  if (keys_.error() != logged_error_) {  // and so does an edit's error (reload errors are logged there)
    logged_error_ = keys_.error();
    if (logged_error_.rfind("edit:", 0) == 0) std::fprintf(stderr, "window: %s\n", logged_error_.c_str());
  }
  win_.set_ui_capture(overlay_->wants_mouse(), overlay_->wants_keyboard());
}

void WindowApp::report_frame_times() {
  report_.interactive = state_.interactive;
  report_.frame_time = frame_times_.all();
  report_.frame_time_still = frame_times_.still();
  report_.frame_time_moving = frame_times_.moving();
}

void WindowApp::count_scene_frame(bool trilinear) {
  WindowReport::SceneFrames& n = report_.scene_frames;
  switch (renderer_->last_path()) {
    case render::FramePath::kCached:
      ++n.cached;
      break;
    case render::FramePath::kRebuilt:
      ++n.redrawn;
      break;
    case render::FramePath::kDirect:
      ++n.direct;
      break;
  }
  if (trilinear) ++n.trilinear;
}

bool WindowApp::track_camera(const render::Camera& cam, double dt) {
  if (last_camera_) frame_times_.add(dt, last_moved_);  // the first frame's dt includes the start-up
  last_moved_ = last_camera_ && !same_pose(cam, *last_camera_);
  last_camera_ = cam;
  return last_moved_;
}

void WindowApp::snapshot() {
  if (o_.report.empty()) return;
  report_frame_times();
  report_.frames_presented = target_ ? target_->presented() : 0;
  report_.animation_time = state_.clock.time();
  if (o_.gpu.validate) report_.validation_messages = ctx_.validation_counter()->load();
  const gpu::AllocatorStats m = ctx_.allocator().stats();
  report_.memory = {m.blocks, m.dedicated_blocks, m.block_bytes, m.allocations, m.allocated_bytes};
  write_report(o_.report, report_);
}

void WindowApp::apply_msaa_request() {
  if (!state_.want_msaa_change) return;
  state_.want_msaa_change = false;
  state_.msaa = state_.msaa > 1 ? 1 : 4;
  renderer_->reconfigure(*target_, renderer_->extent(), state_.msaa);
  const auto samples = static_cast<std::uint32_t>(renderer_->samples());
  state_.status = "MSAA " + std::to_string(samples) + "x";
  if (samples != state_.msaa) state_.status += " (4x is not supported by this device)";
  report_.msaa_changes.push_back({state_.msaa, samples});
}

void WindowApp::poll_keyframes() {
  if (watcher_.path() != keys_.path()) watcher_ = FileWatcher(keys_.path());  // saved to the user copy
  const bool changed = watcher_.poll();
  if (changed && keys_.dirty()) {  // never drop the user's edits silently: they choose in the overlay
    state_.disk_conflict = true;
    state_.status =
        "file changed on disk - Reload / Keep mine (your unsaved table edits are kept until you "
        "choose)";
  }
  const bool reload = state_.want_reload || (changed && !state_.disk_conflict);
  if (reload) {
    state_.want_reload = state_.disk_conflict = false;
    const bool accepted = keys_.reload();
    std::fprintf(stderr, "window: frame %llu, animation time %.3f s, playing %zu keys\n",
                 static_cast<unsigned long long>(target_->presented()),
                 static_cast<double>(state_.clock.time()), keys_.clip().size());
    WindowReport::Reload r{target_->presented(), state_.clock.time(), keys_.clip().size(), {}};
    if (!accepted) r.errors = keys_.rejection();
    (accepted ? report_.reloads : report_.rejections).push_back(std::move(r));
    snapshot();
  }
  if (keys_.generation() != generation_) {
    generation_ = keys_.generation();
    follow_clip(state_, keys_.clip());
  }
}

render::Camera WindowApp::update_camera(double dt) {
  camera_.move(win_.take_held_movement());
  // The drag, and the script's move= (it walks forward by frame time); held keys moved the camera above.
  CameraInput in;
  in.forward = target_->presented() < script_move_until_;
  win_.take_drag(in.drag_dx, in.drag_dy);
  camera_.update(in, static_cast<float>(dt));
  render::Camera cam = base_camera_;
  cam.eye = camera_.position();
  cam.look = camera_.look();
  cam.up = camera_.up();
  return cam;
}

// The scene's PNG through png_capture, recorded in the report once the frame has been read back.
// In compare mode a scene screenshot gets the cells' labels stamped as `render --compare` does, so the
// two give the same bytes (the overlay's labels are ImGui's, not in the scene image).
render::WindowTarget::Capture WindowApp::screenshot(const std::string& path, bool overlay,
                                                    std::string* status) {
  std::vector<anim::Method> labels;
  if (state_.compare && !overlay) labels = state_.compare_methods;
  return [this, path, overlay, labels, write = png_capture(png_, path, status)](const std::uint8_t* rgba,
                                                                                VkExtent2D e) {
    const render::GridLayout grid =
        labels.empty() ? render::GridLayout{} : render::grid_layout(e.width, e.height, labels.size());
    if (grid.cells.empty()) {
      write(rgba, e);
    } else {
      std::vector<std::uint8_t> copy(rgba, rgba + std::size_t(e.width) * e.height * 4);
      render::stamp_labels({copy, int(e.width), int(e.height)}, grid, labels);
      write(copy.data(), e);
    }
    report_.screenshots.push_back({path, {e.width, e.height}, overlay});
  };
}

const LabCurves& WindowApp::lab_curves() {
  if (lab_generation_ != keys_.generation()) {
    lab_ = compute_lab_curves(keys_.clip());
    lab_generation_ = keys_.generation();
  }
  return lab_;
}

void WindowApp::compare_cells(float t) {
  cell_worlds_.clear();
  if (!state_.compare) return;
  for (anim::Method m : state_.compare_methods)
    cell_worlds_.push_back(anim::world_matrix_with(keys_.clip(), m, t));
}

void WindowApp::request_captures(bool quitting) {
  const bool last_frame = quitting || (o_.frames > 0 && target_->presented() + 1 >= std::uint64_t(o_.frames));
  const bool wants_final = !o_.screenshot.empty() || !o_.screenshot_with_overlay.empty();
  if (last_frame && wants_final && !final_capture_requested_) {
    // One capture per frame: the scene screenshot; an overlay screenshot too gets one more frame (frame()).
    if (!o_.screenshot.empty())
      target_->capture_next(screenshot(o_.screenshot, false, nullptr));
    else
      target_->capture_next(screenshot(o_.screenshot_with_overlay, true, nullptr), true);
    final_capture_requested_ = true;
  } else if (state_.want_screenshot) {
    state_.want_screenshot = false;
    target_->capture_next(screenshot(screenshot_name(), false, &state_.status));
  }
}

WindowApp::SurfaceState WindowApp::prepare_surface() {
  if (wait_while_minimised()) return state_.want_quit ? SurfaceState::kQuit : SurfaceState::kMinimised;
  if (win_.take_resized() || target_->needs_recreate() || !swapchain_->valid()) {
    recreate_swapchain();
    if (!swapchain_->valid()) {  // the surface is 0x0 although GLFW does not say minimised
      if (state_.want_quit) return SurfaceState::kQuit;
      glfwWaitEventsTimeout(kMaxEventWait);  // not a busy loop of device-idle + recreate
      return SurfaceState::kNotReady;
    }
  }
  return SurfaceState::kDraw;
}

bool WindowApp::frame(double dt) {
  handle_keys();
  apply_msaa_request();
  poll_keyframes();
  const render::Camera cam = update_camera(dt);
  state_.clock.advance(dt);
  update_stats(dt);
  build_overlay(cam);  // its panels may seek the clock or edit the clip: sample after it

  const bool quitting = state_.want_quit;
  request_captures(quitting);
  const float t = state_.clock.time();
  const bool moving = track_camera(cam, dt);
  const bool trilinear = state_.interactive && moving;
  stats_.trilinear = trilinear;
  compare_cells(t);
  const render::FrameInput fi{.time = t,
                              .skull_world = keys_.world(t),
                              .tag = target_->presented(),
                              .camera = &cam,
                              .trilinear = trilinear,
                              .cells = cell_worlds_};
  if (renderer_->render_frame(*target_, fi)) count_scene_frame(trilinear);
  report_.compare_methods.clear();
  if (state_.compare)
    for (anim::Method m : state_.compare_methods) report_.compare_methods.emplace_back(anim::method_name(m));
  report_.compare_cells = renderer_->last_cells();
  if (!up_reported_ && target_->presented() > 0) {
    up_reported_ = true;
    snapshot();  // the window is up
  }

  const bool done = quitting || (o_.frames > 0 && target_->presented() >= std::uint64_t(o_.frames));
  if (done && !o_.screenshot.empty() && !o_.screenshot_with_overlay.empty()) {
    target_->capture_next(screenshot(o_.screenshot_with_overlay, true, nullptr), true);
    build_overlay(cam);  // the same widgets again, for the overlay screenshot
    renderer_->render_frame(*target_, fi);
  }
  return done;
}

void WindowApp::finish() {
  renderer_->finish(*target_);
  png_.finish();
  if (minimised_logged_) report_.minimised_episodes.push_back(waits_);  // quit while minimised
  report_frame_times();
  report_.frames_presented = target_->presented();
  report_.animation_time = state_.clock.time();
  report_.final_size = {renderer_->extent().width, renderer_->extent().height};
  std::fprintf(
      stderr,
      "window: exit after %llu frames, animation time %.3f s, %llu swapchain recreations, "
      "%llu reloads, %llu rejected, final size %ux%u\n",
      static_cast<unsigned long long>(target_->presented()), static_cast<double>(state_.clock.time()),
      static_cast<unsigned long long>(swapchain_->recreations()),
      static_cast<unsigned long long>(keys_.reloads()), static_cast<unsigned long long>(keys_.rejected()),
      renderer_->extent().width, renderer_->extent().height);
}

int WindowApp::run() {
  double last = glfwGetTime();
  while (true) {
    glfwPollEvents();
    if (win_.should_close() || g_stop) state_.want_quit = true;
    run_script();
    const SurfaceState s = prepare_surface();
    if (s == SurfaceState::kQuit) break;  // closed or signalled with no frame to show
    if (s == SurfaceState::kMinimised)
      last = glfwGetTime();  // the animation does not jump by the time minimised
    if (s != SurfaceState::kDraw) continue;
    const double now = glfwGetTime();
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
  LiveKeyframes keys(keyframes_path(o.scene.keyframes), std::move(assets.clip), stderr,
                     {o.scene.animation, o.scene.node});
  if (o.scene.keyframes.empty()) keys.set_save_path(user_keyframes_copy());  // never the bundled file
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
