#include "app/window/glfw_window.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include "app/window/glfw_keys.h"

namespace qs::app {

std::string display_problem() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((x11 && *x11) || (wayland && *wayland)) return "";
  return "no display: neither DISPLAY nor WAYLAND_DISPLAY is set. Use `quatskull render --time T --out "
         "FILE.png` to render without a window, or run under `xvfb-run -a quatskull`";
}

namespace {
void on_glfw_error(int code, const char* what) {
  std::fprintf(stderr, "glfw: %s (0x%x)\n", what, code);
}
GlfwWindow* self(GLFWwindow* w) {
  return static_cast<GlfwWindow*>(glfwGetWindowUserPointer(w));
}
}  // namespace

GlfwWindow::GlfwWindow(int width, int height, const std::string& title) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit())
    throw NoDisplayError("cannot open the display (glfwInit failed; see the glfw: line above)");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw NoDisplayError("GLFW found no Vulkan loader with window-system support");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw NoDisplayError("cannot create a window on this display");
  }
  glfwSetWindowUserPointer(window_, this);
  // Installed before ImGui's backend, which chains to these.
  glfwSetKeyCallback(window_, on_key);
  glfwSetMouseButtonCallback(window_, on_mouse_button);
  glfwSetCursorPosCallback(window_, on_cursor);
  glfwSetFramebufferSizeCallback(window_, on_framebuffer_size);
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double) { on_other_event(w); });
  glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned) { on_other_event(w); });
  glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int) { on_other_event(w); });
  glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int) { on_other_event(w); });
  glfwSetWindowRefreshCallback(window_, on_other_event);
}

GlfwWindow::~GlfwWindow() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<const char*> GlfwWindow::instance_extensions() {
  std::uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  return std::vector<const char*>(names, names + n);
}

VkSurfaceKHR GlfwWindow::create_surface(VkInstance instance) {
  VkSurfaceKHR s = VK_NULL_HANDLE;
  const VkResult r = glfwCreateWindowSurface(instance, window_, nullptr, &s);
  if (r != VK_SUCCESS) throw std::runtime_error("glfwCreateWindowSurface failed (" + std::to_string(r) + ")");
  return s;
}

VkExtent2D GlfwWindow::framebuffer_size() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {static_cast<std::uint32_t>(w > 0 ? w : 0), static_cast<std::uint32_t>(h > 0 ? h : 0)};
}

bool GlfwWindow::should_close() const {
  return glfwWindowShouldClose(window_);
}
void GlfwWindow::request_close() {
  glfwSetWindowShouldClose(window_, GLFW_TRUE);
}
void GlfwWindow::cancel_close() {
  glfwSetWindowShouldClose(window_, GLFW_FALSE);
}
bool GlfwWindow::iconified() const {
  return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_TRUE;
}
void GlfwWindow::set_title(const std::string& title) {
  glfwSetWindowTitle(window_, title.c_str());
}

void GlfwWindow::poll_events() {
  glfwPollEvents();
}
void GlfwWindow::wait_events(double seconds) {
  glfwWaitEventsTimeout(seconds);
}
double GlfwWindow::time() {
  return glfwGetTime();
}

void GlfwWindow::resize(int width, int height) {
  glfwSetWindowSize(window_, width, height);
}
void GlfwWindow::iconify() {
  glfwIconifyWindow(window_);
}
void GlfwWindow::restore() {
  glfwRestoreWindow(window_);
}

void GlfwWindow::send_key(int glfw_key, int mods, int action) {
  const GLFWkeyfun installed = glfwSetKeyCallback(window_, nullptr);  // GLFW has no getter
  glfwSetKeyCallback(window_, installed);
  if (installed) installed(window_, glfw_key, 0, action, mods);
}

std::vector<Key> GlfwWindow::take_key_presses() {
  std::vector<Key> out;
  out.swap(presses_);
  return out;
}

std::vector<int> GlfwWindow::take_key_taps() {
  std::vector<int> out;
  out.swap(taps_);
  down_since_take_.clear();
  return out;
}

void GlfwWindow::take_drag(float& dx, float& dy) {
  dx = drag_dx_;
  dy = drag_dy_;
  drag_dx_ = drag_dy_ = 0.0f;
}

HeldSeconds GlfwWindow::take_held_movement() {
  const double now = glfwGetTime();
  return {hold_w_.take(now), hold_s_.take(now), hold_a_.take(now), hold_d_.take(now)};
}

bool GlfwWindow::take_resized() {
  const bool r = resized_;
  resized_ = false;
  return r;
}

bool GlfwWindow::take_any_event() {
  const bool e = event_;
  event_ = false;
  return e;
}

void GlfwWindow::on_other_event(GLFWwindow* w) {
  self(w)->event_ = true;
}

void GlfwWindow::on_key(GLFWwindow* w, int key, int, int action, int mods) {
  GlfwWindow* s = self(w);
  s->event_ = true;
  std::vector<int>& down = s->down_since_take_;
  const auto pressed = std::find(down.begin(), down.end(), key);
  if (action == GLFW_PRESS && pressed == down.end()) down.push_back(key);
  if (action == GLFW_RELEASE && pressed != down.end()) {
    down.erase(pressed);
    s->taps_.push_back(key);
  }
  // Tab always reaches the window (hide the overlay even while a field is active); Esc unless a text
  // entry is active, where it is ImGui's cancel (then it closes popups, then quits: quit_prompt.h).
  const bool always = key == GLFW_KEY_TAB || (key == GLFW_KEY_ESCAPE && !s->ui_text_);
  const std::optional<Key> k = key_from_glfw(key, mods);
  if (k &&
      (action == GLFW_PRESS || (action == GLFW_REPEAT && (key == GLFW_KEY_LEFT || key == GLFW_KEY_RIGHT))) &&
      (always || !s->ui_keyboard_))
    s->presses_.push_back(*k);
  KeyHold* hold = key == GLFW_KEY_W   ? &s->hold_w_
                  : key == GLFW_KEY_S ? &s->hold_s_
                  : key == GLFW_KEY_A ? &s->hold_a_
                  : key == GLFW_KEY_D ? &s->hold_d_
                                      : nullptr;
  // Ctrl+S saves; it does not walk the camera back.
  if (hold && action == GLFW_PRESS && !s->ui_keyboard_ && !(mods & GLFW_MOD_CONTROL))
    hold->press(glfwGetTime());
  if (hold && action == GLFW_RELEASE) hold->release(glfwGetTime());
}

void GlfwWindow::on_mouse_button(GLFWwindow* w, int button, int action, int) {
  GlfwWindow* s = self(w);
  s->event_ = true;
  if (button != GLFW_MOUSE_BUTTON_LEFT) return;
  if (action == GLFW_PRESS && !s->ui_mouse_) {
    s->dragging_ = true;
    glfwGetCursorPos(w, &s->last_x_, &s->last_y_);
  } else if (action == GLFW_RELEASE) {
    s->dragging_ = false;
  }
}

void GlfwWindow::on_cursor(GLFWwindow* w, double x, double y) {
  GlfwWindow* s = self(w);
  s->event_ = true;
  if (s->dragging_) {
    s->drag_dx_ += static_cast<float>(x - s->last_x_);
    s->drag_dy_ += static_cast<float>(y - s->last_y_);
  }
  s->last_x_ = x;
  s->last_y_ = y;
}

void GlfwWindow::on_framebuffer_size(GLFWwindow* w, int, int) {
  self(w)->resized_ = true;
  self(w)->event_ = true;
}

}  // namespace qs::app
