#include "app/core/quit_prompt.h"

#include <utility>

#include "app/core/window_state.h"

namespace qs::app {

const char* exit_reason_name(ExitReason r) {
  switch (r) {
    case ExitReason::kNone:
      break;
    case ExitReason::kQuit:
      return "quit";
    case ExitReason::kQuitAfter:
      return "quit-after";
    case ExitReason::kClosed:
      return "closed";
    case ExitReason::kSignal:
      return "signal";
  }
  return "";
}

namespace {
void end_run(WindowState& s, ExitReason why) {
  if (s.quit.reason == ExitReason::kNone) s.quit.reason = why;
  s.quit.prompt = false;
  s.want_quit = true;
}
}  // namespace

void request_quit(WindowState& s, ExitReason why) {
  if (s.want_quit) return;
  const bool askable = why == ExitReason::kQuit || why == ExitReason::kClosed;
  if (!askable || !s.unsaved_edits) {
    end_run(s, why);
    return;
  }
  if (s.quit.prompt || s.quit.save_then_quit) return;
  s.quit.prompt = true;
  s.quit.asked = why;
  ++s.quit.prompts;
}

void ask_before_clip(WindowState& s, const std::string& name) {
  if (s.want_quit || s.quit.prompt || s.quit.save_then_quit) return;
  s.quit.prompt = true;
  s.quit.asked = ExitReason::kNone;
  s.quit.clip = name;
  ++s.quit.prompts;
}

void request_quits(WindowState& s, bool closed, bool signalled, bool time_up) {
  if (closed) request_quit(s, ExitReason::kClosed);
  if (signalled) request_quit(s, ExitReason::kSignal);
  if (time_up) request_quit(s, ExitReason::kQuitAfter);
}

void answer_prompt(WindowState& s, PromptAnswer a) {
  if (!s.quit.prompt) return;
  switch (a) {
    case PromptAnswer::kCancel:
      s.quit.prompt = false;
      s.status = s.quit.clip.empty() ? "quit cancelled: the edits are still unsaved"
                                     : "clip " + s.quit.clip + " not opened: the edits are still unsaved";
      s.quit.clip.clear();
      break;
    case PromptAnswer::kDiscard:
      if (s.quit.clip.empty()) {
        end_run(s, s.quit.asked);
        break;
      }
      s.quit.prompt = false;
      s.quit.discard_edits = true;
      s.want_clip = std::move(s.quit.clip);
      s.quit.clip.clear();
      break;
    case PromptAnswer::kSave:
      s.quit.prompt = false;
      s.quit.save_then_quit = true;
      break;
  }
}

void quit_saved(WindowState& s, bool ok) {
  if (!s.quit.save_then_quit) return;
  s.quit.save_then_quit = false;
  if (!ok) {
    s.quit.clip.clear();
  } else if (s.quit.clip.empty()) {
    end_run(s, s.quit.asked);
  } else {
    s.want_clip = std::move(s.quit.clip);
    s.quit.clip.clear();
  }
}

void escape(WindowState& s) {
  if (s.quit.prompt) {
    answer_prompt(s, PromptAnswer::kCancel);
  } else if (s.popup_open) {
    s.want_close_popups = true;
  } else {
    request_quit(s, ExitReason::kQuit);
  }
}

}  // namespace qs::app
