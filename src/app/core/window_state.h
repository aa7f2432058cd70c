// What the window's controls change, shared by the key handling (window/window_app.cpp) and the
// overlay panels.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "anim/compare.h"
#include "anim/playback.h"
#include "app/core/key_field.h"
#include "app/core/quat_display.h"
#include "app/core/quit_prompt.h"
#include "render/compare_grid.h"

namespace qs::app {

// Speed steps of [ and ]: halve / double, kept within [1/16, 16].
inline constexpr double kMinSpeed = 1.0 / 16.0, kMaxSpeed = 16.0;
// ← / → step while paused (the book's 30 Hz animation rate).
inline constexpr double kStepSeconds = 1.0 / 30.0;

struct WindowStats {
  double fps = 0.0;            // presented frames per second over the last half second
  double frame_ms = 0.0;       // average frame time over the same window
  double last_frame_ms = 0.0;  // the last frame's interval
  bool idle = false;           // the window settles (draws nothing new) and stops drawing after this frame
  double cpu_ms = 0.0;         // renderer update + record + submit for the last frame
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
  // L: the skinned --model's pose twice in the compare grid, LBS | DQS (--compare-skin); never with
  // `compare` (each turns the other off).
  bool compare_skin = false;
  bool want_screenshot = false;  // F12 or the overlay's button
  bool want_msaa_change = false;
  bool want_quit = false;
  std::string status;  // last action's message, e.g. "saved screenshot-....png"
  // The keyframes file changed on disk while the table had unsaved edits: the overlay asks
  // "Reload / Keep mine" (want_reload: Reload was chosen).
  bool disk_conflict = false;
  bool want_reload = false;  // also Revert: back to the file on disk (an undo step)

  // --- Not losing work (issue 21): the quit prompt, undo / redo, Esc's order ------------------------
  QuitState quit;              // quit_prompt.h
  bool unsaved_edits = false;  // the keyframe table differs from the file (EditorSession::act keeps it)
  bool want_undo = false, want_redo = false, want_save = false;  // Ctrl+Z, Ctrl+Shift+Z / Ctrl+Y, Ctrl+S
  bool popup_open = false;         // an ImGui popup was open in the last frame (Esc closes it)
  bool want_close_popups = false;  // Esc asked to close it
  bool scale_locked = true;        // the editor's uniform-scale lock (reset for each selected key)
  int scale_lock_key = -1;         // the key scale_locked was set for
  // The overlay's edits of one drag or one typed entry share a gesture number (one undo step).
  std::uint64_t edit_gesture = 0;
  std::uint32_t edit_active_id = 0;  // the ImGui item active when the gesture number was last looked at
  std::optional<FieldRequest> focus_request;  // the script's focus=: keyboard focus into that field
  std::vector<FieldRequest> field_edits;      // the script's edit=: as if typed and confirmed
  std::string want_clip;  // the Clips menu or F:clip=NAME chose this bundled clip (clip_menu.h opens it)
  bool want_next_clip = false;  // N: the bundled clip after the one playing (clip_menu.h)
};

// The stats line's text: "F fps  M ms (CPU C ms)  WxH MODE  MSAA Nx  N frames"; while the window
// settles before idling (st.idle) "idle, last frame M ms (CPU ...)  ..." and, before the first
// half-second rate window (fps 0), "frame M ms (CPU ...)  ...": never a rate of zero.
std::string stats_text(const WindowStats& st);
// The window title: "quatskull - F fps"; "quatskull - idle" while the window settles (st.idle), since a
// window that stops drawing has no rate and the last one would stay up; "quatskull" before a rate.
std::string window_title(const WindowStats& st);

// Requests that the editor or the overlay acts on in the next frame, and a prompt to open or close (the
// idle gate draws for them: the close button is no input event).
bool editor_requests_pending(const WindowState& s);

// The keys' actions, so the overlay buttons and the keyboard do exactly the same thing.
void toggle_pause(WindowState& s);
void change_speed(WindowState& s, double factor);  // × factor, clamped
void step(WindowState& s, int direction);          // ±kStepSeconds, only while paused
void restart(WindowState& s);
// I / the overlay's checkbox: interactive mode on or off, said in the status line.
void toggle_interactive(WindowState& s);
void toggle_compare(WindowState& s);
// L / the overlay's checkbox: LBS | DQS side by side on or off (only with a skinned model: else the status
// line says there is none).
void toggle_compare_skin(WindowState& s);
// The compare grid's cells' labels: the methods with C, "LBS" and "DQS" with L, none in the single view.
std::vector<render::CellLabel> compare_cell_labels(const WindowState& s);
// This frame's compare cells at `t`: with L both skinnings at `world` (the clip's placement), with C one
// world per method from `clip`; none in the single view. Cleared and refilled.
void compare_cell_worlds(const WindowState& s, const anim::Clip& clip, const glm::mat4& world, float t,
                         std::vector<glm::mat4>& worlds, std::vector<render::SkinMode>& skins);
// The lab panel's checkbox for `m`: on appends it to compare_methods, off removes it, except the last
// one (the grid always has a cell; the status line says so).
void set_compare_method(WindowState& s, anim::Method m, bool on);
bool compare_method_selected(const WindowState& s, anim::Method m);
// After a new clip (reload or edit): the clock takes the clip's range and loop flag but keeps its time
// (wrapped into the new range), speed and pause state.
void follow_clip(WindowState& s, const anim::Clip& clip);

}  // namespace qs::app
