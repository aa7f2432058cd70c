// The overlay's parts that are drawn whether or not the panels are shown (Tab): the unsaved-edits prompt
// (an ImGui modal: Save / Discard / Cancel, quit_prompt.h), and Esc closing an open popup.
#pragma once

#include "app/core/window_state.h"

namespace qs::app {

// At the start of the overlay's frame, before any widget: closes every popup when Esc asked to.
void close_popups_if_asked(WindowState& s);
// After the panels: the prompt while s.quit.prompt (its buttons answer through answer_prompt), and
// s.popup_open for the next Esc.
void draw_quit_prompt(WindowState& s);

}  // namespace qs::app
