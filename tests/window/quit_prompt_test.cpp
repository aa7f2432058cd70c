// Ending a run without losing work (app/core/quit_prompt.h): Esc's order (the prompt, then a popup, then
// quit), the prompt only with unsaved edits and only for Esc and the close button, its three answers,
// and a refused save keeping the window open.
#include <gtest/gtest.h>

#include "app/core/camera.h"
#include "app/core/key_actions.h"
#include "app/core/quit_prompt.h"
#include "app/core/window_state.h"

namespace {

using qs::app::ExitReason;
using qs::app::PromptAnswer;
using qs::app::WindowState;

TEST(QuitPrompt, WithoutEditsEscAndCloseQuitAtOnce) {
  for (ExitReason why : {ExitReason::kQuit, ExitReason::kClosed}) {
    WindowState s;
    qs::app::request_quit(s, why);
    EXPECT_TRUE(s.want_quit);
    EXPECT_FALSE(s.quit.prompt);
    EXPECT_EQ(s.quit.reason, why);
    EXPECT_EQ(s.quit.prompts, 0u);
  }
  EXPECT_STREQ(qs::app::exit_reason_name(ExitReason::kQuit), "quit");
  EXPECT_STREQ(qs::app::exit_reason_name(ExitReason::kQuitAfter), "quit-after");
  EXPECT_STREQ(qs::app::exit_reason_name(ExitReason::kClosed), "closed");
  EXPECT_STREQ(qs::app::exit_reason_name(ExitReason::kSignal), "signal");
}

TEST(QuitPrompt, QuitAfterAndSignalNeverAsk) {
  for (ExitReason why : {ExitReason::kQuitAfter, ExitReason::kSignal}) {
    WindowState s;
    s.unsaved_edits = true;
    qs::app::request_quit(s, why);
    EXPECT_TRUE(s.want_quit);
    EXPECT_EQ(s.quit.reason, why);
    EXPECT_EQ(s.quit.prompts, 0u);
  }
  WindowState s;  // even while the prompt shows
  s.unsaved_edits = true;
  qs::app::request_quit(s, ExitReason::kClosed);
  qs::app::request_quit(s, ExitReason::kSignal);
  EXPECT_TRUE(s.want_quit);
  EXPECT_FALSE(s.quit.prompt);
  EXPECT_EQ(s.quit.reason, ExitReason::kSignal);
}

TEST(QuitPrompt, UnsavedEditsAskOnceAndCancelKeepsRunning) {
  WindowState s;
  s.unsaved_edits = true;
  qs::app::request_quit(s, ExitReason::kClosed);
  EXPECT_FALSE(s.want_quit);
  EXPECT_TRUE(s.quit.prompt);
  EXPECT_TRUE(qs::app::editor_requests_pending(s));  // drawn although the close button is no input
  s.quit.shown = true;                               // the overlay opened it
  EXPECT_FALSE(qs::app::editor_requests_pending(s));
  qs::app::request_quit(s, ExitReason::kClosed);  // clicked again while it shows
  EXPECT_EQ(s.quit.prompts, 1u);
  qs::app::answer_prompt(s, PromptAnswer::kCancel);
  EXPECT_FALSE(s.quit.prompt);
  EXPECT_FALSE(s.want_quit);
  qs::app::request_quit(s, ExitReason::kQuit);
  EXPECT_EQ(s.quit.prompts, 2u);
  qs::app::answer_prompt(s, PromptAnswer::kDiscard);
  EXPECT_TRUE(s.want_quit);
  EXPECT_EQ(s.quit.reason, ExitReason::kQuit);  // what opened the prompt
}

TEST(QuitPrompt, SaveQuitsOnlyWhenWritten) {
  WindowState s;
  s.unsaved_edits = true;
  qs::app::request_quit(s, ExitReason::kClosed);
  qs::app::answer_prompt(s, PromptAnswer::kSave);
  EXPECT_TRUE(s.quit.save_then_quit);
  EXPECT_FALSE(s.want_quit);
  qs::app::quit_saved(s, false);  // refused: the window stays open, the prompt closed
  EXPECT_FALSE(s.want_quit);
  EXPECT_FALSE(s.quit.prompt);
  EXPECT_FALSE(s.quit.save_then_quit);
  qs::app::request_quit(s, ExitReason::kClosed);
  qs::app::answer_prompt(s, PromptAnswer::kSave);
  qs::app::quit_saved(s, true);
  EXPECT_TRUE(s.want_quit);
  EXPECT_EQ(s.quit.reason, ExitReason::kClosed);
  EXPECT_EQ(s.quit.prompts, 2u);
}

TEST(QuitPrompt, EscClosesThePromptThenPopupsThenQuits) {
  WindowState s;
  qs::app::CameraController cam;
  s.unsaved_edits = true;
  s.popup_open = true;  // the ? help
  qs::app::apply_key(qs::app::Key::kEscape, s, cam);
  EXPECT_TRUE(s.want_close_popups);
  EXPECT_FALSE(s.quit.prompt);
  s.want_close_popups = false;
  s.popup_open = false;
  qs::app::apply_key(qs::app::Key::kEscape, s, cam);
  EXPECT_TRUE(s.quit.prompt);
  s.popup_open = true;  // the prompt is an ImGui popup too: Esc is its Cancel
  qs::app::apply_key(qs::app::Key::kEscape, s, cam);
  EXPECT_FALSE(s.quit.prompt);
  EXPECT_FALSE(s.want_close_popups);
  EXPECT_FALSE(s.want_quit);
  s.unsaved_edits = false;
  s.popup_open = false;
  qs::app::apply_key(qs::app::Key::kEscape, s, cam);
  EXPECT_TRUE(s.want_quit);
  EXPECT_EQ(s.quit.reason, ExitReason::kQuit);
}

TEST(QuitPrompt, ChordsRequestUndoRedoAndSave) {
  WindowState s;
  qs::app::CameraController cam;
  qs::app::apply_key(qs::app::Key::kCtrlZ, s, cam);
  EXPECT_TRUE(s.want_undo);
  qs::app::apply_key(qs::app::Key::kCtrlShiftZ, s, cam);
  EXPECT_TRUE(s.want_redo);
  s.want_redo = false;
  qs::app::apply_key(qs::app::Key::kCtrlY, s, cam);
  EXPECT_TRUE(s.want_redo);
  qs::app::apply_key(qs::app::Key::kCtrlS, s, cam);
  EXPECT_TRUE(s.want_save);
  EXPECT_TRUE(qs::app::editor_requests_pending(s));
}

}  // namespace
