#include "app/window/script_target.h"

#include <GLFW/glfw3.h>

#include "app/window/glfw_keys.h"

namespace qs::app {

void WindowScriptTarget::press(Key k) {
  const GlfwChord c = glfw_chord(k);
  const auto down = [&](int key, int mods) {
    win_.send_key(key, mods, GLFW_PRESS);
    down_.push_back({key, mods, presented_});
  };
  if (c.mods & GLFW_MOD_CONTROL) down(GLFW_KEY_LEFT_CONTROL, GLFW_MOD_CONTROL);
  if (c.mods & GLFW_MOD_SHIFT) down(GLFW_KEY_LEFT_SHIFT, c.mods);
  down(c.key, c.mods);
}

void WindowScriptTarget::release_due(std::uint64_t presented) {
  presented_ = presented;
  if (down_.empty() || down_.back().pressed_at >= presented) return;
  for (auto it = down_.rbegin(); it != down_.rend(); ++it) win_.send_key(it->key, it->mods, GLFW_RELEASE);
  down_.clear();
}

}  // namespace qs::app
