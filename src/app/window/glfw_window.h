// The desktop window: GLFW set-up (only ever called on the window path, never by `render`), the
// Vulkan surface, and input gathered from GLFW callbacks. Key presses are queued as events so a short
// tap between two slow software frames is never lost; held keys (W/S/A/D) are timed from their press
// and release events.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "app/core/camera.h"
#include "app/core/key.h"

struct GLFWwindow;

namespace qs::app {

// No display to open a window on (exit code 4).
struct NoDisplayError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// "" when DISPLAY or WAYLAND_DISPLAY is set, else the sentence to print.
std::string display_problem();

// The script hook's steps resize, iconify, restore and press keys here (window/script_target.h).
class GlfwWindow final {
 public:
  // glfwInit + a resizable window without a GL context. Throws NoDisplayError when GLFW cannot
  // initialise or has no Vulkan surface support.
  GlfwWindow(int width, int height, const std::string& title);
  ~GlfwWindow();
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  // The instance extensions GLFW needs for a surface (VK_KHR_surface + the platform's).
  static std::vector<const char*> instance_extensions();
  VkSurfaceKHR create_surface(VkInstance instance);
  VkExtent2D framebuffer_size() const;
  bool should_close() const;
  void request_close();
  void cancel_close();  // the close button asked, but the unsaved-edits prompt answers it
  bool iconified() const;
  void set_title(const std::string& title);
  // glfwPollEvents; glfwWaitEventsTimeout (blocks until an event or `seconds` passed); glfwGetTime.
  static void poll_events();
  static void wait_events(double seconds);
  static double time();

  // Input since the last take_*: presses of the keys the window acts on (glfw_keys.h) and the left-drag
  // in pixels. A drag that started on the overlay (ImGui wanted the mouse) is not a camera drag.
  std::vector<Key> take_key_presses();
  void take_drag(float& dx, float& dy);
  // Seconds W/S/A/D were held since the last call (press/release times from glfwGetTime); a key
  // pressed while ImGui had the keyboard does not count.
  HeldSeconds take_held_movement();
  // The framebuffer size changed (GLFW's callback) since the last call.
  bool take_resized();
  // Any input or window event (key, text, mouse button or motion, scroll, focus, expose, resize, a
  // script's key press) since the last call: the idle gate's "input" (core/idle_gate.h).
  bool take_any_event();
  // GLFW key codes pressed and released again since the last call, with no call in between: ImGui
  // 1.86's backend only sets io.KeysDown, so such a tap (xdotool's Return, a quick Esc while a slow frame
  // draws) would never be seen down and a text entry would not take its Return; the overlay shows each
  // of them down for one frame (Overlay::begin_frame).
  std::vector<int> take_key_taps();
  // A movement key (W/S/A/D) is down: the camera keeps moving without new events.
  bool holding_movement() const {
    return hold_w_.down() || hold_s_.down() || hold_a_.down() || hold_d_.down();
  }
  // Set by the overlay each frame: while ImGui uses the mouse / keyboard, the window ignores them; while
  // a text entry is active (`text`) even Esc is ImGui's (it cancels the entry).
  void set_ui_capture(bool mouse, bool keyboard, bool text) {
    ui_mouse_ = mouse;
    ui_keyboard_ = keyboard;
    ui_text_ = text;
  }

  // glfwSetWindowSize, glfwIconifyWindow, glfwRestoreWindow.
  void resize(int width, int height);
  void iconify();
  void restore();
  // A key event as GLFW would deliver it (GLFW_PRESS / GLFW_RELEASE), through the installed key
  // callback: ImGui's backend first, which chains to this window's. The script hook's key presses.
  void send_key(int glfw_key, int mods, int action);

 private:
  static void on_key(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void on_mouse_button(GLFWwindow* w, int button, int action, int mods);
  static void on_cursor(GLFWwindow* w, double x, double y);
  static void on_framebuffer_size(GLFWwindow* w, int width, int height);
  static void on_other_event(GLFWwindow* w);  // scroll, text, focus, expose: only "something happened"

  GLFWwindow* window_ = nullptr;
  std::vector<Key> presses_;
  std::vector<int> down_since_take_, taps_;  // for take_key_taps
  bool dragging_ = false;
  double last_x_ = 0.0, last_y_ = 0.0;
  float drag_dx_ = 0.0f, drag_dy_ = 0.0f;
  bool resized_ = false;
  bool event_ = false;
  bool ui_mouse_ = false, ui_keyboard_ = false, ui_text_ = false;
  KeyHold hold_w_, hold_s_, hold_a_, hold_d_;
};

}  // namespace qs::app
