#include "app/demo_app.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <memory>
#include <optional>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/camera.h"
#include "app/demo_keyframes.h"
#include "app/demo_script.h"
#include "app/demo_state.h"
#include "app/exit_codes.h"
#include "app/file_watcher.h"
#include "app/overlay.h"
#include "app/overlay_panels.h"
#include "app/paths.h"
#include "app/window_glfw.h"
#include "gpu/swapchain.h"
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

// The clock follows a new clip (reload or edit) but keeps its time, speed and pause state.
void rebuild_clock(DemoState& s, const anim::Clip& clip) {
  anim::PlaybackClock c(clip.start_time(), clip.end_time(), clip.loop());
  c.set_speed(s.clock.speed());
  c.set_paused(s.clock.paused());
  c.seek(s.clock.time());
  s.clock = c;
}

class Demo {
 public:
  Demo(const WindowOptions& o, gpu::Context& ctx, GlfwWindow& win, SceneAssets& assets, LiveKeyframes& keys)
      : o_(o),
        ctx_(ctx),
        win_(win),
        keys_(keys),
        watcher_(keys.path()),
        base_camera_(assets.scene.camera),
        script_(parse_script(o.script)) {
    surface_.emplace(ctx.instance(), win.create_surface(ctx.instance()));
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

    rebuild_clock(state_, keys_.clip());
    state_.clock.restart();
    if (o.time_given) state_.clock.seek(o.time);
    state_.clock.set_paused(o.paused);
    state_.show_panels = !o.no_overlay;
    generation_ = keys_.generation();
  }

  ~Demo() {
    // Everything that uses the device is idle and gone before the swapchain and the surface.
    if (renderer_ && target_) renderer_->finish(*target_);
    overlay_.reset();
    target_.reset();
    renderer_.reset();
    swapchain_.reset();
    surface_.reset();
  }

  int run();

 private:
  void handle_keys();
  void run_script();
  bool wait_while_minimised();  // true: minimised this iteration (nothing rendered)
  void recreate_swapchain();
  void update_stats(double dt);
  void build_overlay(const render::Camera& cam);

  const WindowOptions& o_;
  gpu::Context& ctx_;
  GlfwWindow& win_;
  LiveKeyframes& keys_;
  FileWatcher watcher_;
  render::Camera base_camera_;
  CameraController camera_;
  DemoState state_;
  DemoStats stats_;
  std::uint64_t generation_ = 0;
  std::vector<ScriptStep> script_;
  std::size_t script_next_ = 0;
  std::optional<std::chrono::steady_clock::time_point> script_minimised_until_;
  bool minimised_logged_ = false;
  std::uint64_t waits_ = 0;
  render::PngWriter png_;

  std::optional<Surface> surface_;
  std::unique_ptr<gpu::Swapchain> swapchain_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::WindowTarget> target_;
  std::unique_ptr<Overlay> overlay_;

  double stat_time_ = 0.0;
  std::uint64_t stat_frames_ = 0;
  double title_time_ = 0.0;
};

void Demo::handle_keys() {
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
      case GLFW_KEY_F2:
        state_.want_msaa_change = true;
        break;
      case GLFW_KEY_F12:
        state_.want_screenshot = true;
        break;
      case GLFW_KEY_M:
        state_.show_path = !state_.show_path;
        break;
      case GLFW_KEY_TAB:
        state_.show_panels = !state_.show_panels;
        break;
      default:
        break;
    }
  }
}

void Demo::run_script() {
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
    }
  }
}

bool Demo::wait_while_minimised() {
  const VkExtent2D fb = win_.framebuffer_size();
  const bool minimised = win_.iconified() || fb.width == 0 || fb.height == 0 || script_minimised_until_;
  if (!minimised) {
    if (minimised_logged_)
      std::fprintf(stderr, "window: restored after %llu event waits\n",
                   static_cast<unsigned long long>(waits_));
    minimised_logged_ = false;
    return false;
  }
  if (!minimised_logged_) {
    std::fprintf(stderr, "window: minimised; waiting for events\n");
    minimised_logged_ = true;
    waits_ = 0;
  }
  ++waits_;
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

void Demo::recreate_swapchain() {
  renderer_->finish(*target_);  // pending screenshots are written from the old buffers first
  if (!swapchain_->recreate(win_.framebuffer_size())) return;  // 0x0: try again after the next event
  target_->swapchain_changed();
  overlay_->swapchain_changed();
  renderer_->reconfigure(*target_, swapchain_->extent(), state_.msaa);
  std::fprintf(stderr, "window: swapchain recreated %ux%u\n", swapchain_->extent().width,
               swapchain_->extent().height);
}

void Demo::update_stats(double dt) {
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
}

void Demo::build_overlay(const render::Camera& cam) {
  overlay_->begin_frame();
  const VkExtent2D e = renderer_->extent();
  if (state_.show_path) {
    const glm::mat4 vp =
        render::projection_matrix(cam, float(e.width) / float(e.height)) * render::view_matrix(cam);
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    draw_motion_path(keys_.clip(), state_.clock.time(), vp, size.x, size.y);
  }
  if (state_.show_panels) draw_panels(state_, keys_, watcher_, stats_);
  overlay_->end_frame();
  win_.set_ui_capture(overlay_->wants_mouse(), overlay_->wants_keyboard());
}

int Demo::run() {
  double last = glfwGetTime();
  bool final_capture_requested = false;
  while (true) {
    glfwPollEvents();
    if (win_.should_close() || g_stop) state_.want_quit = true;
    run_script();
    if (wait_while_minimised()) {
      if (state_.want_quit) break;  // closed or signalled while minimised: there is no frame to show
      last = glfwGetTime();         // the animation does not jump by the time spent minimised
      continue;
    }
    if (win_.take_resized() || target_->needs_recreate() || !swapchain_->valid()) {
      recreate_swapchain();
      if (!swapchain_->valid()) {  // the surface is 0x0 although GLFW does not say minimised
        if (state_.want_quit) break;
        glfwWaitEventsTimeout(kMaxEventWait);  // not a busy loop of device-idle + recreate
        continue;
      }
    }
    const double now = glfwGetTime();
    const double dt = now - last;
    last = now;

    handle_keys();
    if (state_.want_msaa_change) {
      state_.want_msaa_change = false;
      state_.msaa = state_.msaa > 1 ? 1 : 4;
      renderer_->reconfigure(*target_, renderer_->extent(), state_.msaa);
      state_.status = "MSAA " + std::to_string(int(renderer_->samples())) + "x";
      if (renderer_->samples() != state_.msaa) state_.status += " (4x is not supported by this device)";
      std::fprintf(stderr, "window: %s\n", state_.status.c_str());
    }
    if (watcher_.poll()) {
      const bool had_edits = keys_.dirty();
      if (keys_.reload() && had_edits)
        state_.status = "the file changed on disk: unsaved table edits were replaced";
      std::fprintf(stderr, "window: frame %llu, animation time %.3f s, playing %zu keys\n",
                   static_cast<unsigned long long>(target_->presented()),
                   static_cast<double>(state_.clock.time()), keys_.clip().size());
    }
    if (keys_.generation() != generation_) {
      generation_ = keys_.generation();
      rebuild_clock(state_, keys_.clip());
    }

    CameraInput in;
    in.forward = win_.key_down(GLFW_KEY_W);
    in.back = win_.key_down(GLFW_KEY_S);
    in.left = win_.key_down(GLFW_KEY_A);
    in.right = win_.key_down(GLFW_KEY_D);
    win_.take_drag(in.drag_dx, in.drag_dy);
    camera_.update(in, static_cast<float>(dt));
    state_.clock.advance(dt);

    render::Camera cam = base_camera_;
    cam.eye = camera_.position();
    cam.look = camera_.look();
    cam.up = camera_.up();
    update_stats(dt);
    build_overlay(cam);

    const bool quitting = state_.want_quit;
    const bool last_frame =
        quitting || (o_.frames > 0 && target_->presented() + 1 >= std::uint64_t(o_.frames));
    const bool wants_final = !o_.screenshot.empty() || !o_.screenshot_with_overlay.empty();
    if (last_frame && wants_final && !final_capture_requested) {
      // One capture per frame: the scene screenshot; an overlay screenshot too gets one more frame below.
      if (!o_.screenshot.empty())
        target_->capture_next(png_capture(png_, o_.screenshot, nullptr));
      else
        target_->capture_next(png_capture(png_, o_.screenshot_with_overlay, nullptr), true);
      final_capture_requested = true;
    } else if (state_.want_screenshot) {
      state_.want_screenshot = false;
      target_->capture_next(png_capture(png_, screenshot_name(), &state_.status));
    }
    const float t = state_.clock.time();
    const render::FrameInput fi{.time = t,
                                .skull_world = anim::world_matrix(keys_.clip().sample(t)),
                                .tag = target_->presented(),
                                .camera = &cam};
    renderer_->render_frame(*target_, fi);

    const bool done = quitting || (o_.frames > 0 && target_->presented() >= std::uint64_t(o_.frames));
    if (done && !o_.screenshot.empty() && !o_.screenshot_with_overlay.empty()) {
      target_->capture_next(png_capture(png_, o_.screenshot_with_overlay, nullptr), true);
      build_overlay(cam);  // the same widgets again, for the overlay screenshot
      renderer_->render_frame(*target_, fi);
    }
    if (done) break;
    const double title_now = glfwGetTime();
    if (title_now - title_time_ > 0.5) {
      title_time_ = title_now;
      char title[96];
      std::snprintf(title, sizeof title, "quatskull - %.1f fps", stats_.fps);
      win_.set_title(title);
    }
  }
  renderer_->finish(*target_);
  png_.finish();
  std::fprintf(
      stderr,
      "window: exit after %llu frames, animation time %.3f s, %llu swapchain recreations, "
      "%llu reloads, %llu rejected, final size %ux%u\n",
      static_cast<unsigned long long>(target_->presented()), static_cast<double>(state_.clock.time()),
      static_cast<unsigned long long>(swapchain_->recreations()),
      static_cast<unsigned long long>(keys_.reloads()), static_cast<unsigned long long>(keys_.rejected()),
      renderer_->extent().width, renderer_->extent().height);
  return kExitOk;
}

}  // namespace

int run_window(const WindowOptions& o) {
  if (o.gpu.list_devices) return run_with_gpu(o.gpu, nullptr);
  const std::string problem = display_problem();
  if (!problem.empty()) {
    std::fprintf(stderr, "quatskull: %s\n", problem.c_str());
    return kExitNoDisplay;
  }
  parse_script(o.script);  // a bad test hook is a usage error before anything opens
  SceneAssets assets = load_scene_assets(o.scene);
  LiveKeyframes keys(
      o.scene.keyframes.empty() ? default_keyframes_path() : std::filesystem::path(o.scene.keyframes),
      assets.clip);
  const VkExtent2D size = parse_size(o.scene.size);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    GlfwWindow win(static_cast<int>(size.width), static_cast<int>(size.height), "quatskull");
    std::shared_ptr<const std::atomic<std::uint32_t>> counter;
    int rc = kExitOk;
    {
      gpu::ContextOptions co{.validate = o.gpu.validate, .device_index = o.gpu.device};
      co.instance_extensions = GlfwWindow::instance_extensions();
      co.device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
      gpu::Context ctx(co);
      counter = ctx.validation_counter();
      {
        Demo demo(o, ctx, win, assets, keys);
        rc = demo.run();
      }
    }  // destroy-time validation reports (leaks) are counted too
    if (o.gpu.validate) {
      const std::uint32_t n = counter->load();
      std::fprintf(stderr, "validation: %u messages\n", n);
      if (n > 0 && rc == kExitOk) rc = kExitBadInput;
    }
    return rc;
  } catch (const NoDisplayError& e) {
    std::fprintf(stderr, "quatskull: %s\n", e.what());
    return kExitNoDisplay;
  } catch (const gpu::NoDeviceError& e) {
    std::fprintf(stderr, "quatskull: %s\n", e.what());
    return kExitNoVulkan;
  }
}

}  // namespace qs::app
