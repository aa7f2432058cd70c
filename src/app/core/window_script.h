// Test hook: a scripted sequence of window operations at given presented-frame numbers, so a window
// test can resize, minimise and restore the window while it runs (--script-window, hidden from --help).
//
//   --script-window "5:640x480,10:1024x700,15:iconify=400,20:restore,25:800x600"
//
// `F:WxH` resizes the window to W x H once F frames have been presented; `F:iconify=MS` iconifies it and
// then treats the window as minimised for MS milliseconds (an X server without a window manager, such as
// a bare Xvfb, ignores iconify requests, so the hook does not rely on the window actually being
// unmapped), after which it restores it; `F:restore` restores at once; `F:key=NAME` acts as if the key
// was pressed (NAME: a key_name of key.h: F2, F12, M, I, C, R, V, K, N, L, Tab, Space, Home, Left, Right,
// [, ], Escape, and the chords Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y, Ctrl+S), through the same handler as real key
// presses; `F:move=N` moves the camera forward for the next N frames as if W were held (a moving camera for
// the frame-time report and interactive mode); `F:clip=NAME` opens a bundled demonstration clip
// (bundled_clips.h: skull, turns, pitch, twist) as the Clips menu does. The editor's steps (issue 21):
// `F:focus=K.FIELD` puts the keyboard focus into that field's text entry of key K, as a Ctrl+click does
// (FIELD: a key_field_name of key_field.h: time, translation.x|y|z, scale, scale.x|y|z, axis.x|y|z, degrees,
// quaternion.x|y|z|w); `F:edit=K.FIELD=VALUE` sets it as if typed and confirmed;
// `F:answer=save|discard|cancel` answers the unsaved-edits prompt; `F:close` acts as the window's close
// button. Key names with modifiers use '+': `F:key=Ctrl+Shift+Z`. ScriptRunner (script_runner.h) plays the
// steps.
#pragma once

#include <string>
#include <vector>

#include "app/core/key.h"
#include "app/core/key_field.h"
#include "app/core/quit_prompt.h"

namespace qs::app {

struct ScriptStep {
  enum class Kind { kResize, kIconify, kRestore, kKey, kMove, kFocus, kEdit, kAnswer, kClose, kClip };
  long long frame = 0;
  Kind kind = Kind::kResize;
  int width = 0, height = 0;                    // kResize
  int milliseconds = 0;                         // kIconify
  Key key = Key::kEscape;                       // kKey
  int frames = 0;                               // kMove
  FieldRequest field;                           // kFocus, kEdit (with its value)
  PromptAnswer answer = PromptAnswer::kCancel;  // kAnswer
  std::string clip;                             // kClip: a bundled clip's name
};

// Throws std::invalid_argument("--script-window: ...") for a malformed script.
std::vector<ScriptStep> parse_script(const std::string& text);

}  // namespace qs::app
