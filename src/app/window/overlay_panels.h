// The overlay's ImGui panels: stats, playback (timeline, play/pause, speed), the keyframe table with
// add / delete / edit / save, the controls help, and the keyframe file's error. Only widgets here: every
// action goes through WindowState helpers or LiveKeyframes, which are unit-tested.
#pragma once

#include <glm/mat4x4.hpp>

#include "anim/clip.h"
#include "app/core/file_watcher.h"
#include "app/core/live_keyframes.h"
#include "app/core/window_state.h"

namespace qs::app {

// The controls, one per line ("key  action"); shared by --help and the help panel.
extern const char* const kControlsHelp;

void draw_panels(WindowState& state, LiveKeyframes& keys, FileWatcher& watcher, const WindowStats& stats);

// The translation path over the whole clip as a polyline and, at each key, a small axis gizmo (x red,
// y green, z blue) showing the key's rotation, projected with `view_proj` into a `width` x `height`
// window. Drawn on ImGui's background list: behind the panels, never in the scene image.
void draw_motion_path(const anim::Clip& clip, float time, const glm::mat4& view_proj, float width,
                      float height);

}  // namespace qs::app
