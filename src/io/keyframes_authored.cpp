// Reading the author's forms back out of a keyframes file, and writing edits into its own text.
#include "io/keyframes_authored.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include <glm/trigonometric.hpp>

#include "base/format_number.h"
#include "base/json_write.h"
#include "io/json.h"
#include "io/keyframes_json.h"
#include "math/quat.h"

namespace qs::io {

namespace {

using json::Type;
using json::Value;

// Byte offsets from the reader's line:column positions (columns count code points).
class Offsets {
 public:
  explicit Offsets(const std::string& text) : text_(text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  std::optional<std::size_t> at(json::Position p) const {
    if (p.line < 1 || static_cast<std::size_t>(p.line) > starts_.size()) return std::nullopt;
    std::size_t i = starts_[static_cast<std::size_t>(p.line - 1)];
    if (i == 0 && text_.rfind("\xEF\xBB\xBF", 0) == 0) i = 3;  // the reader skips a byte-order mark
    for (int c = 1; c < p.column && i < text_.size(); ++c) {
      ++i;
      while (i < text_.size() && (static_cast<unsigned char>(text_[i]) & 0xC0) == 0x80) ++i;
    }
    return i < text_.size() ? std::optional(i) : std::nullopt;
  }

 private:
  const std::string& text_;
  std::vector<std::size_t> starts_;
};

// End of the JSON value that starts at `b` (the text is valid JSON: only strings need care).
std::size_t value_end(const std::string& t, std::size_t b) {
  int depth = 0;
  for (std::size_t i = b; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '"') {
      for (++i; i < t.size() && t[i] != '"'; ++i)
        if (t[i] == '\\') ++i;
      if (depth == 0) return i + 1;
    } else if (c == '{' || c == '[') {
      ++depth;
    } else if (c == '}' || c == ']') {
      if (depth == 0) return i;  // the end of a number or literal that closes its container
      if (--depth == 0) return i + 1;
    } else if (depth == 0 && (c == ',' || c == ' ' || c == '\n' || c == '\r' || c == '\t')) {
      return i;
    }
  }
  return t.size();
}

struct Reader {
  const std::string& text;
  Offsets offsets{text};
  bool ok = true;

  Span span(const Value& v) {
    const std::optional<std::size_t> b = offsets.at(v.pos());
    if (!b) {
      ok = false;
      return {};
    }
    return {*b, value_end(text, *b)};
  }
  static glm::vec3 vec3(const Value& v) {
    return {float(v.item(0).number()), float(v.item(1).number()), float(v.item(2).number())};
  }
  void rotation(const Value& r, AuthoredKey& k) {
    k.rotation = span(r);
    if (const std::optional<json::Member> q = r.find("quaternion")) {
      const Value it = q->value;
      const math::AxisAngle aa = math::to_axis_angle(
          math::normalize(math::Quat{float(it.item(0).number()), float(it.item(1).number()),
                                     float(it.item(2).number()), float(it.item(3).number())}));
      k.fields.axis = aa.axis;
      k.fields.degrees = glm::degrees(aa.radians);  // as the editor's to_row derives it
      return;
    }
    k.axis_degrees = true;
    k.fields.axis = vec3(r.find("axis")->value);
    k.fields.degrees = float(r.find("degrees")->value.number());
    k.axis = span(r.find("axis")->value);
    k.degrees = span(r.find("degrees")->value);
  }
  AuthoredKey key(const Value& v) {
    AuthoredKey k;
    k.whole = span(v);
    for (const json::Member m : v.members()) {
      if (m.key.text_equals("time")) {
        k.fields.time = float(m.value.number());
        k.time = span(m.value);
      } else if (m.key.text_equals("translation")) {
        k.fields.translation = vec3(m.value);
        k.translation = span(m.value);
      } else if (m.key.text_equals("scale")) {
        k.uniform_scale = m.value.is(Type::Number);
        const float s = float(m.value.number());
        k.fields.scale = k.uniform_scale ? glm::vec3(s) : vec3(m.value);
        k.scale = span(m.value);
      } else if (m.key.text_equals("rotation")) {
        rotation(m.value, k);
      } else if (m.key.text_equals("interpolation")) {
        const std::string word = m.value.text();
        k.fields.interpolation = anim::interpolation_from_word(word).value_or(anim::Interpolation::Linear);
        k.interpolation = span(m.value);
      }
    }
    return k;
  }
};

}  // namespace

std::optional<AuthoredFile> read_authored(std::string text) {
  if (!parse_keyframes(text, "").ok()) return std::nullopt;
  AuthoredFile f;
  f.text = std::move(text);
  // The Document reads from the text it parsed: parse f.text itself, which outlives it here.
  json::ParseResult p = json::parse(f.text);
  if (!p.document) return std::nullopt;
  Reader r{f.text};
  for (const json::Member m : p.document->root().members()) {
    if (m.key.text_equals("loop")) {
      f.loop = m.value.boolean();
      f.loop_value = r.span(m.value);
    } else if (m.key.text_equals("keyframes")) {
      const std::optional<std::size_t> at = r.offsets.at(m.key.pos());
      if (!at) return std::nullopt;
      f.keyframes_key = *at;
      for (const Value k : m.value.items()) f.keys.push_back(r.key(k));
    }
  }
  if (!r.ok || f.keys.empty()) return std::nullopt;
  return f;
}

namespace {

// The shortest text that reads back as `v` ("0.25", "30", "1e-07"), and "0" for -0: an edited value
// is written as a person would type it.
std::string shortest(float v) {
  return v == 0.0f ? "0" : base::shortest(v);
}

std::string vec(glm::vec3 v) {
  return base::json::array(std::initializer_list<float>{v.x, v.y, v.z}, shortest);
}

std::string scale_text(glm::vec3 s, bool uniform_allowed) {
  return uniform_allowed && s.x == s.y && s.y == s.z ? shortest(s.x) : vec(s);
}

std::string quaternion_text(const KeyFields& k) {
  const math::Quat q = math::from_axis_angle(k.axis, glm::radians(k.degrees));
  return base::json::object(
      {{"quaternion", base::json::array(std::initializer_list<float>{q.x, q.y, q.z, q.w}, shortest)}});
}

// Spaces before the key's '{' on its line: a new key's second line is indented one more.
std::string indent_of(const std::string& t, std::size_t at) {
  const std::size_t line = t.rfind('\n', at);
  const std::size_t from = line == std::string::npos ? 0 : line + 1;
  return std::string(at - from, ' ');
}

// A key added in the editor, in the bundled skull.json's style (two lines, axis + degrees).
std::string new_key(const KeyFields& k, const std::string& indent) {
  std::string out = "{\"time\": " + shortest(k.time) + ", \"translation\": " + vec(k.translation) +
                    ", \"scale\": " + scale_text(k.scale, true) + ",\n" + indent +
                    " \"rotation\": {\"axis\": " + vec(k.axis) + ", \"degrees\": " + shortest(k.degrees) +
                    "}";
  if (k.interpolation != anim::Interpolation::Linear)
    out += ", \"interpolation\": \"" + std::string(anim::interpolation_word(k.interpolation)) + "\"";
  return out + "}";
}

// An edited key: its own text with only the changed values replaced (and a missing one appended).
std::string edited_key(const std::string& t, const AuthoredKey& a, const KeyFields& k) {
  const KeyFields& o = a.fields;
  std::vector<std::pair<Span, std::string>> edits;
  std::string appended;
  if (k.time != o.time) edits.emplace_back(a.time, shortest(k.time));
  if (k.translation != o.translation) edits.emplace_back(a.translation, vec(k.translation));
  if (k.scale != o.scale) {
    if (a.scale.empty())
      appended += ", \"scale\": " + scale_text(k.scale, true);
    else
      edits.emplace_back(a.scale, scale_text(k.scale, a.uniform_scale));
  }
  if (a.axis_degrees) {
    if (k.axis != o.axis) edits.emplace_back(a.axis, vec(k.axis));
    if (k.degrees != o.degrees) edits.emplace_back(a.degrees, shortest(k.degrees));
  } else if (k.axis != o.axis || k.degrees != o.degrees) {
    edits.emplace_back(a.rotation, quaternion_text(k));
  }
  if (k.interpolation != o.interpolation) {
    const std::string word = "\"" + std::string(anim::interpolation_word(k.interpolation)) + "\"";
    if (!a.interpolation.empty())
      edits.emplace_back(a.interpolation, word);
    else
      appended += ", \"interpolation\": " + word;
  }
  std::sort(edits.begin(), edits.end(),
            [](const auto& x, const auto& y) { return x.first.begin > y.first.begin; });
  std::string out = t.substr(a.whole.begin, a.whole.end - a.whole.begin);
  out.insert(out.size() - 1, appended);  // before the closing '}'
  for (const auto& [span, text] : edits) out.replace(span.begin - a.whole.begin, span.end - span.begin, text);
  return out;
}

// The text before the key list, with "loop" changed (or added) when it must be.
std::string head(const AuthoredFile& f, bool loop, std::string& tail) {
  const std::size_t first = f.keys.front().whole.begin, last = f.keys.back().whole.end;
  std::string before = f.text.substr(0, first);
  tail = f.text.substr(last);
  if (loop == f.loop) return before;
  const std::string value = loop ? "true" : "false";
  if (f.loop_value.empty()) {
    before.insert(f.keyframes_key, "\"loop\": " + value + ",\n" + indent_of(f.text, f.keyframes_key));
  } else if (f.loop_value.end <= first) {
    before.replace(f.loop_value.begin, f.loop_value.end - f.loop_value.begin, value);
  } else {
    tail.replace(f.loop_value.begin - last, f.loop_value.end - f.loop_value.begin, value);
  }
  return before;
}

}  // namespace

std::string write_authored(const AuthoredFile& f, const std::vector<KeyFields>& keys,
                           const std::vector<int>& origin, bool loop) {
  const std::string indent = indent_of(f.text, f.keys.front().whole.begin);
  const std::string sep =
      f.keys.size() >= 2 ? f.text.substr(f.keys[0].whole.end, f.keys[1].whole.begin - f.keys[0].whole.end)
                         : ",\n" + indent;
  std::string tail;
  std::string out = head(f, loop, tail);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (i) out += sep;
    const int o = i < origin.size() ? origin[i] : -1;
    if (o >= 0 && static_cast<std::size_t>(o) < f.keys.size())
      out += edited_key(f.text, f.keys[static_cast<std::size_t>(o)], keys[i]);
    else
      out += new_key(keys[i], indent);
  }
  if (keys.empty()) {  // no key left: an empty list (not a valid clip, so never saved; kept well-formed)
    const std::size_t open = out.rfind('[');
    if (open != std::string::npos) out.erase(open + 1);
  }
  return out + tail;
}

}  // namespace qs::io
