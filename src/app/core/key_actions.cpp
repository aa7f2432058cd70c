#include "app/core/key_actions.h"

namespace qs::app {

namespace {
// The editor's chords and N: requests the editor session and the Clips menu act on in the next frame.
void apply_chord(Key k, WindowState& state) {
  state.want_next_clip = state.want_next_clip || k == Key::kN;
  state.want_undo = state.want_undo || k == Key::kCtrlZ;
  state.want_redo = state.want_redo || k == Key::kCtrlShiftZ || k == Key::kCtrlY;
  state.want_save = state.want_save || k == Key::kCtrlS;
}
// The display toggles: what is drawn and how, not the clock or the camera.
void apply_toggle(Key k, WindowState& state) {
  switch (k) {
    case Key::kM:
      state.show_path = !state.show_path;
      break;
    case Key::kV:
      state.rotation_display = next_display(state.rotation_display);
      break;
    case Key::kK:  // a skinned model: LBS <-> DQS (nothing to switch without one)
      if (state.has_skin) state.skin_dqs = !state.skin_dqs;
      break;
    case Key::kL:
      toggle_compare_skin(state);
      break;
    case Key::kI:
      toggle_interactive(state);
      break;
    case Key::kTab:
      state.show_panels = !state.show_panels;
      break;
    default:
      break;
  }
}
}  // namespace

void apply_key(Key k, WindowState& state, CameraController& camera) {
  switch (k) {
    case Key::kEscape:
      escape(state);
      break;
    case Key::kCtrlZ:
    case Key::kCtrlShiftZ:
    case Key::kCtrlY:
    case Key::kCtrlS:
    case Key::kN:
      apply_chord(k, state);
      break;
    case Key::kSpace:
      toggle_pause(state);
      break;
    case Key::kLeftBracket:
      change_speed(state, 0.5);
      break;
    case Key::kRightBracket:
      change_speed(state, 2.0);
      break;
    case Key::kLeft:
      step(state, -1);
      break;
    case Key::kRight:
      step(state, +1);
      break;
    case Key::kHome:
      restart(state);
      break;
    case Key::kR:
      camera.reset();
      break;
    case Key::kC:
      toggle_compare(state);
      break;
    case Key::kF2:
      state.want_msaa_change = true;
      break;
    case Key::kF12:
      state.want_screenshot = true;
      break;
    case Key::kM:
    case Key::kV:
    case Key::kK:
    case Key::kL:
    case Key::kI:
    case Key::kTab:
      apply_toggle(k, state);
      break;
  }
}

}  // namespace qs::app
