// Ending a run without losing work: Esc and the window's close button ask Save / Discard / Cancel while
// the keyframe table has unsaved edits; --quit-after (frames or seconds) and SIGINT/SIGTERM end the run
// at once, edits or not (a test or a service manager cannot answer a prompt). Plain state and free
// functions over WindowState, so the keys, the overlay's prompt and the script hook share them and the
// order is unit-tested without a window.
#pragma once

#include <cstdint>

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
  ExitReason asked = ExitReason::kNone;   // what opened it: kQuit (Esc) or kClosed
  std::uint64_t prompts = 0;              // how many times it was shown
  bool save_then_quit = false;            // Save was answered: the editor saves, then calls quit_saved
};

// A request to end the run: kQuit and kClosed open the prompt when s.unsaved_edits (once: a second
// request while it shows changes nothing), else end the run; kQuitAfter and kSignal end it at once.
void request_quit(WindowState& s, ExitReason why);
// The loop's checks, in this order: the close button (kClosed), a signal, --quit-after-seconds's time.
void request_quits(WindowState& s, bool closed, bool signalled, bool time_up);
// Cancel: the prompt closes, the run goes on. Discard: the run ends, nothing written. Save: sets
// save_then_quit for the editor (EditorSession::act), whose outcome comes back through quit_saved.
void answer_prompt(WindowState& s, PromptAnswer a);
// After the prompt's Save: written, the run ends; refused, the prompt closes and the window stays open
// (the editor shows the rule that failed).
void quit_saved(WindowState& s, bool ok);
// Esc, in order: the prompt showing, Cancel; an ImGui popup open (the ? help, a combo), close it; else a
// kQuit request. (A focused text entry never sees this: ImGui takes that Esc and cancels the entry.)
void escape(WindowState& s);

}  // namespace qs::app
