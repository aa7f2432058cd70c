#include "app/core/script_runner.h"

#include <algorithm>
#include <utility>

#include "base/format_number.h"

namespace qs::app {

ScriptRunner::ScriptRunner(std::vector<ScriptStep> steps, std::FILE* log)
    : steps_(std::move(steps)), log_(log) {}

void ScriptRunner::run_due(std::uint64_t presented, Clock::time_point now, ScriptTarget& target) {
  while (next_ < steps_.size() && presented >= std::uint64_t(steps_[next_].frame))
    run(steps_[next_++], presented, now, target);
}

void ScriptRunner::run(const ScriptStep& s, std::uint64_t presented, Clock::time_point now,
                       ScriptTarget& target) {
  switch (s.kind) {
    case ScriptStep::Kind::kResize:
      if (log_) std::fprintf(log_, "window: script: resize to %dx%d\n", s.width, s.height);
      target.resize(s.width, s.height);
      break;
    case ScriptStep::Kind::kIconify:
      if (log_) std::fprintf(log_, "window: script: iconify for %d ms\n", s.milliseconds);
      target.iconify();
      minimised_until_ = now + std::chrono::milliseconds(s.milliseconds);
      break;
    case ScriptStep::Kind::kRestore:
      if (log_) std::fprintf(log_, "window: script: restore\n");
      target.restore();
      minimised_until_.reset();
      break;
    case ScriptStep::Kind::kKey:
      if (log_) std::fprintf(log_, "window: script: key %s\n", key_name(s.key));
      target.press(s.key);
      break;
    case ScriptStep::Kind::kFocus:
    case ScriptStep::Kind::kEdit:
    case ScriptStep::Kind::kAnswer:
    case ScriptStep::Kind::kClose:
      run_editor_step(s, target);
      break;
    case ScriptStep::Kind::kMove:
      if (log_) std::fprintf(log_, "window: script: move forward for %d frames\n", s.frames);
      move_until_ = presented + std::uint64_t(s.frames);
      break;
    case ScriptStep::Kind::kClip:
      if (log_) std::fprintf(log_, "window: script: clip %s\n", s.clip.c_str());
      clip_ = s.clip;
      break;
  }
}

void ScriptRunner::run_editor_step(const ScriptStep& s, ScriptTarget& target) {
  const char* field = key_field_name(s.field.field);
  if (s.kind == ScriptStep::Kind::kFocus) {
    if (log_) std::fprintf(log_, "window: script: focus key %d %s\n", s.field.key, field);
    target.focus(s.field);
  } else if (s.kind == ScriptStep::Kind::kEdit) {
    if (log_)
      std::fprintf(log_, "window: script: edit key %d %s = %s\n", s.field.key, field,
                   base::shortest(s.field.value).c_str());
    target.edit(s.field);
  } else if (s.kind == ScriptStep::Kind::kAnswer) {
    const char* word = s.answer == PromptAnswer::kSave      ? "save"
                       : s.answer == PromptAnswer::kDiscard ? "discard"
                                                            : "cancel";
    if (log_) std::fprintf(log_, "window: script: answer %s\n", word);
    target.answer(s.answer);
  } else {
    if (log_) std::fprintf(log_, "window: script: close\n");
    target.close();
  }
}

std::optional<std::string> ScriptRunner::take_clip() {
  return std::exchange(clip_, std::nullopt);
}

double ScriptRunner::minimised_wait(Clock::time_point now, double max_wait, ScriptTarget& target) {
  if (!minimised_until_) return max_wait;
  if (now >= *minimised_until_) {
    minimised_until_.reset();
    target.restore();
    if (log_) std::fprintf(log_, "window: script: restore\n");
    return 0.0;
  }
  return std::min(max_wait, std::chrono::duration<double>(*minimised_until_ - now).count());
}

}  // namespace qs::app
