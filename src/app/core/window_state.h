// What the window's controls change, shared by the key handling (window/window_app.cpp) and the
// overlay panels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/compare.h"
#include "anim/playback.h"
#include "app/core/quat_display.h"

namespace qs::app {

// Speed steps of [ and ]: halve / double, kept within [1/16, 16].
inline constexpr double kMinSpeed = 1.0 / 16.0, kMaxSpeed = 16.0;
// ← / → step while paused (the book's 30 Hz animation rate).
inline constexpr double kStepSeconds = 1.0 / 30.0;

struct WindowStats {
  double fps = 0.0;       // presented frames per second over the last half second
  double frame_ms = 0.0;  // average frame time over the same window
  double cpu_ms = 0.0;    // renderer update + record + submit for the last frame
  std::uint32_t width = 0, height = 0;
  std::uint32_t msaa = 1;
  std::string present_mode;
  std::uint64_t frames = 0;
  std::uint64_t recreations = 0;
  const char* scene_path = "";  // how the renderer drew the last frame (static layer cached or not)
  bool trilinear = false;       // the last frame used trilinear filtering (interactive mode, camera moving)
};

struct WindowState {
  anim::PlaybackClock clock{0.0f, 0.0f, true};
  bool show_panels = true;  // Tab
  bool show_path = true;    // M
  // C: the interpolation lab's compare grid (render/compare_grid.h), one cell per method in
  // compare_methods (in the order they were chosen; never empty), with the lab panel's plots.
  bool compare = false;
  std::vector<anim::Method> compare_methods{anim::kAllMethods.begin(), anim::kAllMethods.end()};
  bool compare_changed = false;  // toggled since the overlay last drew (it folds the Keyframes panel)
  // I: while the camera moves, draw with trilinear instead of anisotropic filtering (about half the
  // frame time on lavapipe); the first frame after it stops is the exact picture again.
  bool interactive = true;
  std::uint32_t msaa = 1;  // what F2 asked for (the renderer clamps it)
  int selected_key = 0;
  // How the keyframe table and editor show rotations (a click on the table's rotation header cycles).
  RotationDisplay rotation_display = RotationDisplay::AxisAngle;
  // K: how a skinned --model is skinned (issue 22: LBS or DQS); has_skin: there is one to switch.
  bool has_skin = false;
  bool skin_dqs = false;
  bool want_screenshot = false;  // F12 or the overlay's button
  bool want_msaa_change = false;
  bool want_quit = false;
  std::string status;  // last action's message, e.g. "saved screenshot-....png"
  // The keyframes file changed on disk while the table had unsaved edits: the overlay asks
  // "Reload / Keep mine" (want_reload: Reload was chosen).
  bool disk_conflict = false;
  bool want_reload = false;
};

// The keys' actions, so the overlay buttons and the keyboard do exactly the same thing.
void toggle_pause(WindowState& s);
void change_speed(WindowState& s, double factor);  // × factor, clamped
void step(WindowState& s, int direction);          // ±kStepSeconds, only while paused
void restart(WindowState& s);
// I / the overlay's checkbox: interactive mode on or off, said in the status line.
void toggle_interactive(WindowState& s);
void toggle_compare(WindowState& s);
// The lab panel's checkbox for `m`: on appends it to compare_methods, off removes it, except the last
// one (the grid always has a cell; the status line says so).
void set_compare_method(WindowState& s, anim::Method m, bool on);
bool compare_method_selected(const WindowState& s, anim::Method m);
// After a new clip (reload or edit): the clock takes the clip's range and loop flag but keeps its time
// (wrapped into the new range), speed and pause state.
void follow_clip(WindowState& s, const anim::Clip& clip);

}  // namespace qs::app
