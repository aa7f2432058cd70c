// Ending a run (or leaving the clip) without losing work: Esc, the window's close button and opening a
// bundled clip (the Clips menu, N, F:clip=) ask Save / Discard / Cancel while the keyframe table has
// unsaved edits; --quit-after (frames or seconds) and SIGINT/SIGTERM end the run
// at once, edits or not (a test or a service manager cannot answer a prompt). Plain state and free
// functions over WindowState, so the keys, the overlay's prompt and the script hook share them and the
// order is unit-tested without a window.
#pragma once

#include <cstdint>
#include <string>

namespace qs::app {

struct WindowState;

// Why the run ended: the report's "exit_reason".
enum class ExitReason { kNone, kQuit, kQuitAfter, kClosed, kSignal };
// "quit" (Esc, or the prompt answered after it), "quit-after", "closed" (the close button), "signal";
// "" for kNone.
const char* exit_reason_name(ExitReason r);

enum class PromptAnswer { kSave, kDiscard, kCancel };

struct QuitState {
  ExitReason reason = ExitReason::kNone;  // set once the run is to end (with WindowState::want_quit)
  bool prompt = false;                    // the unsaved-edits prompt is to show
  bool shown = false;                     // the overlay drew it in the last frame
  ExitReason asked = ExitReason::kNone;   // what opened it: kQuit (Esc) or kClosed; kNone for a clip
  std::string clip;                       // it asks before opening this bundled clip ("": before quitting)
  std::uint64_t prompts = 0;              // how many times it was shown
  bool save_then_quit = false;            // Save was answered: the editor saves, then calls quit_saved
  bool discard_edits = false;             // Discard was answered for `clip`: open it over the edits
};

// A request to end the run: kQuit and kClosed open the prompt when s.unsaved_edits (once: a second
// request while it shows changes nothing), else end the run; kQuitAfter and kSignal end it at once.
void request_quit(WindowState& s, ExitReason why);
// The loop's checks, in this order: the close button (kClosed), a signal, --quit-after-seconds's time.
void request_quits(WindowState& s, bool closed, bool signalled, bool time_up);
// Opening bundled clip `name` over unsaved edits: opens the prompt for it (once: nothing changes while
// a prompt shows or a Save it asked for is pending). clip_menu.h's open_requested_clip calls it.
void ask_before_clip(WindowState& s, const std::string& name);
// Cancel: the prompt closes, the run goes on (with the clip it asked about: nothing opened). Discard: the
// run ends, nothing written (for a clip: s.want_clip again, with quit.discard_edits, so the clip opens
// over the edits). Save: sets save_then_quit for the editor (EditorSession::act), whose outcome comes
// back through quit_saved.
void answer_prompt(WindowState& s, PromptAnswer a);
// After the prompt's Save: written, the run ends (for a clip: s.want_clip again, the clip opens);
// refused, the prompt closes and the window stays open with the clip it had (the editor shows the rule
// that failed).
void quit_saved(WindowState& s, bool ok);
// Esc, in order: the prompt showing, Cancel; an ImGui popup open (the ? help, a combo), close it; else a
// kQuit request. (A focused text entry never sees this: ImGui takes that Esc and cancels the entry.)
void escape(WindowState& s);

}  // namespace qs::app
