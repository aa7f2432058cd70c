#include "app/core/window_script.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "app/core/bundled_clips.h"

namespace qs::app {

namespace {
long long number(const std::string& s, const std::string& step) {
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < 0 || v > 100000000)
    throw std::invalid_argument("--script-window: bad number '" + s + "' in '" + step + "'");
  return v;
}
// F:clip=NAME: NAME must be a bundled clip's (the error lists them).
std::string clip_name(const std::string& name, const std::string& step) {
  if (const std::optional<BundledClip> c = find_bundled_clip(name)) return c->name;
  std::string names;
  for (const BundledClip& c : bundled_clips()) names += (names.empty() ? "" : ", ") + std::string(c.name);
  throw std::invalid_argument("--script-window: unknown clip '" + name + "' in '" + step +
                              "' (bundled: " + names + ")");
}
Key key_code(const std::string& name, const std::string& step) {
  if (const std::optional<Key> k = key_from_name(name)) return *k;
  throw std::invalid_argument("--script-window: unknown key '" + name + "' in '" + step + "'");
}
// KEY.FIELD of focus= and edit=, e.g. "2.translation.x".
FieldRequest field_of(const std::string& spec, const std::string& step) {
  const std::size_t dot = spec.find('.');
  if (dot == std::string::npos)
    throw std::invalid_argument("--script-window: expected KEY.FIELD (e.g. 2.time), got '" + spec + "' in '" +
                                step + "'");
  FieldRequest f;
  f.key = static_cast<int>(number(spec.substr(0, dot), step));
  const std::string name = spec.substr(dot + 1);
  const std::optional<KeyField> k = key_field_from_name(name);
  if (!k)
    throw std::invalid_argument("--script-window: unknown field '" + name + "' in '" + step +
                                "' (time, translation.x|y|z, scale, scale.x|y|z, axis.x|y|z, degrees, "
                                "quaternion.x|y|z|w)");
  f.field = *k;
  return f;
}
// from_chars: the same in every locale (strtof would read "0,5" under a German LC_NUMERIC).
float value_of(const std::string& s, const std::string& step) {
  float v = 0.0f;
  const char* end = s.data() + s.size();
  const std::from_chars_result r = std::from_chars(s.data(), end, v);
  if (s.empty() || r.ec != std::errc() || r.ptr != end || !std::isfinite(v))
    throw std::invalid_argument("--script-window: bad value '" + s + "' in '" + step + "' (a finite number)");
  return v;
}
PromptAnswer answer_of(const std::string& s, const std::string& step) {
  if (s == "save") return PromptAnswer::kSave;
  if (s == "discard") return PromptAnswer::kDiscard;
  if (s == "cancel") return PromptAnswer::kCancel;
  throw std::invalid_argument("--script-window: expected answer=save|discard|cancel, got '" + step + "'");
}
// The editor's steps: focus=K.FIELD, edit=K.FIELD=VALUE, answer=WORD, close. False: not one of them.
bool editor_step(const std::string& action, const std::string& step, ScriptStep& s) {
  if (action == "close") {
    s.kind = ScriptStep::Kind::kClose;
  } else if (action.rfind("focus=", 0) == 0) {
    s.kind = ScriptStep::Kind::kFocus;
    s.field = field_of(action.substr(6), step);
  } else if (action.rfind("edit=", 0) == 0) {
    const std::string rest = action.substr(5);
    const std::size_t eq = rest.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("--script-window: expected edit=KEY.FIELD=VALUE, got '" + step + "'");
    s.kind = ScriptStep::Kind::kEdit;
    s.field = field_of(rest.substr(0, eq), step);
    s.field.value = value_of(rest.substr(eq + 1), step);
  } else if (action.rfind("answer=", 0) == 0) {
    s.kind = ScriptStep::Kind::kAnswer;
    s.answer = answer_of(action.substr(7), step);
  } else {
    return false;
  }
  return true;
}
}  // namespace

std::vector<ScriptStep> parse_script(const std::string& text) {
  std::vector<ScriptStep> out;
  std::stringstream ss(text);
  std::string step;
  while (std::getline(ss, step, ',')) {
    if (step.empty()) continue;
    const std::size_t colon = step.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("--script-window: expected FRAME:ACTION, got '" + step + "'");
    ScriptStep s;
    s.frame = number(step.substr(0, colon), step);
    const std::string action = step.substr(colon + 1);
    if (editor_step(action, step, s)) {
      // focus=, edit=, answer=, close
    } else if (action == "restore") {
      s.kind = ScriptStep::Kind::kRestore;
    } else if (action.rfind("key=", 0) == 0) {
      s.kind = ScriptStep::Kind::kKey;
      s.key = key_code(action.substr(4), step);
    } else if (action.rfind("clip=", 0) == 0) {
      s.kind = ScriptStep::Kind::kClip;
      s.clip = clip_name(action.substr(5), step);
    } else if (action.rfind("move=", 0) == 0) {
      s.kind = ScriptStep::Kind::kMove;
      s.frames = static_cast<int>(number(action.substr(5), step));
    } else if (action.rfind("iconify", 0) == 0) {
      s.kind = ScriptStep::Kind::kIconify;
      s.milliseconds = 500;
      if (action.size() > 7) {
        if (action[7] != '=')
          throw std::invalid_argument("--script-window: expected iconify=MS, got '" + step + "'");
        s.milliseconds = static_cast<int>(number(action.substr(8), step));
      }
    } else {
      const std::size_t x = action.find('x');
      if (x == std::string::npos)
        throw std::invalid_argument("--script-window: unknown action '" + action + "'");
      s.kind = ScriptStep::Kind::kResize;
      s.width = static_cast<int>(number(action.substr(0, x), step));
      s.height = static_cast<int>(number(action.substr(x + 1), step));
      if (s.width < 1 || s.height < 1 || s.width > 8192 || s.height > 8192)
        throw std::invalid_argument("--script-window: size out of range in '" + step + "'");
    }
    if (!out.empty() && s.frame < out.back().frame)
      throw std::invalid_argument("--script-window: frames must not decrease ('" + step + "')");
    out.push_back(s);
  }
  return out;
}

}  // namespace qs::app
