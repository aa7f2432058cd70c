// What the --script-window steps act on in the program: the GLFW window (resize, iconify, restore, the
// close button) and the window's state (the editor's focus= / edit= requests, the prompt's answer). A
// key= step is sent as GLFW key events through the installed key callback, so ImGui sees it exactly as
// a real key (Escape in a focused text entry cancels the entry) and the window's own handler filters it
// the same way; the release follows once a frame has been drawn (ImGui 1.86 reads key state per frame,
// so a press and its release between two frames would be lost).
#pragma once

#include <cstdint>
#include <vector>

#include "app/core/script_runner.h"
#include "app/core/window_state.h"
#include "app/window/glfw_window.h"

namespace qs::app {

class WindowScriptTarget final : public ScriptTarget {
 public:
  WindowScriptTarget(GlfwWindow& win, WindowState& state) : win_(win), state_(state) {}

  void resize(int width, int height) override { win_.resize(width, height); }
  void iconify() override { win_.iconify(); }
  void restore() override { win_.restore(); }
  // The chord's modifiers (left Ctrl, left Shift) go down first and come up last.
  void press(Key k) override;
  void focus(const FieldRequest& f) override { state_.focus_request = f; }
  void edit(const FieldRequest& f) override { state_.field_edits.push_back(f); }
  void answer(PromptAnswer a) override { answer_prompt(state_, a); }
  void close() override { win_.request_close(); }

  // Once per loop iteration with the frames presented so far: releases the keys pressed before the
  // last frame drawn.
  void release_due(std::uint64_t presented);
  // A scripted key is still down: the idle gate keeps drawing until it is released.
  bool keys_down() const { return !down_.empty(); }

 private:
  struct Down {
    int key = 0, mods = 0;
    std::uint64_t pressed_at = 0;  // frames presented when it went down
  };
  GlfwWindow& win_;
  WindowState& state_;
  std::vector<Down> down_;  // in press order; released in reverse
  std::uint64_t presented_ = 0;
};

}  // namespace qs::app
