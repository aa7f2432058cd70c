// Validator: maps the positioned JSON tree to anim::Keyframe, collecting every problem with the
// line:column of the offending value. The rules are documented in docs/keyframes-format.md.
#include "io/keyframes_json.h"

#include <cfloat>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <numbers>
#include <stdexcept>
#include <utility>

#include <glm/geometric.hpp>

#include "base/format_number.h"
#include "io/json.h"
#include "io/suggest.h"
#include "math/quat.h"

namespace qs::io {

namespace {

using json::Position;
using json::Type;
using json::Value;

// Quaternions within this of unit length are taken as written (printed floats are never exactly
// unit); up to kQuatWarn they are normalized with a warning; beyond that they are an error.
constexpr double kQuatSilent = 1e-6;
constexpr double kQuatWarn = 1e-3;
// Degrees are converted with deg·π/180 in float: beyond this deg·π overflows.
constexpr float kMaxDegrees = 1e38f;

// Six digits: enough to see how far off a length is, without float noise like 1.00199997.
std::string fmt(double v) {
  return base::significant(v, base::kMessageDigits);
}

std::string lowercase(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return s;
}

std::string in_quotes(std::string_view s) {
  return "'" + std::string(s) + "'";
}

std::string join(const std::string& path, std::string_view field) {
  return path.empty() ? std::string(field) : path + "." + std::string(field);
}

std::string index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

struct TooManyErrors {};

class Validator {
 public:
  explicit Validator(std::string file) : file_(std::move(file)) {}

  std::vector<Diagnostic> take() {
    if (warnings_ > kMaxWarnings)
      ds_.push_back(
          {file_, 0, 0, "", std::to_string(warnings_ - kMaxWarnings) + " more warnings not shown", true});
    return std::move(ds_);
  }
  bool failed() const { return errors_ > 0; }

  void error(Position p, const std::string& path, std::string message) {
    if (errors_ == kMaxErrors) {
      ds_.push_back({file_, p.line, p.column, "",
                     "too many errors; stopping after " + std::to_string(kMaxErrors), false});
      throw TooManyErrors{};
    }
    ++errors_;
    ds_.push_back({file_, p.line, p.column, path, std::move(message), false});
  }
  void warning(Position p, const std::string& path, std::string message) {
    if (warnings_++ < kMaxWarnings) ds_.push_back({file_, p.line, p.column, path, std::move(message), true});
  }
  // "must be <expected>, got a string": `v` has the wrong JSON type.
  void wrong_type(const Value& v, const std::string& path, const std::string& expected) {
    error(v.pos(), path, "must be " + expected + ", got " + json::type_name(v.type()));
  }

  // Reports unknown fields (with a suggestion) and duplicates. True when `v` is an object.
  bool object(const Value& v, const std::string& path, std::initializer_list<std::string_view> known) {
    if (!v.is(Type::Object)) {
      wrong_type(v, path, "an object");
      return false;
    }
    const auto members = v.members();
    for (auto it = members.begin(); it != members.end(); ++it) {
      const json::Member m = *it;
      const std::string name = m.key.text();
      bool is_known = false;
      for (std::string_view k : known) is_known = is_known || k == name;
      if (!is_known) {
        std::string msg = "unknown field";
        const std::string guess = closest_match(name, known);
        if (!guess.empty()) msg += " (did you mean " + in_quotes(guess) + "?)";
        error(m.key.pos(), join(path, name), msg);
        continue;
      }
      for (auto earlier = members.begin(); earlier != it; ++earlier) {
        if ((*earlier).key.text_equals(name)) {
          const Position f = (*earlier).key.pos();
          error(m.key.pos(), join(path, name),
                "duplicate field (first given at " + std::to_string(f.line) + ":" + std::to_string(f.column) +
                    ")");
          break;
        }
      }
    }
    return true;
  }

  std::optional<Value> required(const Value& obj, const std::string& path, std::string_view field) {
    const std::optional<json::Member> m = obj.find(field);
    if (!m) error(obj.pos(), path, "missing required field " + in_quotes(field));
    return m ? std::optional<Value>(m->value) : std::nullopt;
  }

  // A finite number that fits a 32-bit float.
  std::optional<float> number(const Value& v, const std::string& path) {
    if (!v.is(Type::Number)) {
      wrong_type(v, path, "a number");
      return std::nullopt;
    }
    if (v.out_of_range() || !std::isfinite(v.number()) || std::fabs(v.number()) > FLT_MAX) {
      error(v.pos(), path, v.text() + " is out of range (a 32-bit float holds at most about 3.4e38)");
      return std::nullopt;
    }
    return static_cast<float>(v.number());
  }

  // An array of exactly n numbers; each bad element is reported on its own.
  bool numbers(const Value& v, const std::string& path, std::size_t n, float* out, const char* shape) {
    if (!v.is(Type::Array)) {
      wrong_type(v, path, std::string("an array ") + shape);
      return false;
    }
    const std::size_t count = v.size();
    if (count != n) {
      error(v.pos(), path,
            "must have " + std::to_string(n) + " numbers " + shape + ", got " + std::to_string(count));
      return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < n; ++i) {
      const std::optional<float> f = number(v.item(i), index(path, i));
      if (f) out[i] = *f;
      ok = ok && f.has_value();
    }
    return ok;
  }

  // Translation and scale components: beyond anim::kMaxMagnitude interpolation could overflow.
  bool bounded(const Value& v, const std::string& path, float f) {
    if (std::fabs(f) <= anim::kMaxMagnitude) return true;
    error(v.pos(), path,
          v.text() + " is too large (translation and scale components must be within ±" +
              fmt(anim::kMaxMagnitude) + " so that interpolating between keys stays finite)");
    return false;
  }

  std::optional<glm::vec3> scale(const Value& v, const std::string& path) {
    if (v.is(Type::Number)) {
      const std::optional<float> s = number(v, path);
      if (!s) return std::nullopt;
      if (*s <= 0.0f) {
        error(v.pos(), path, "must be greater than 0 (got " + v.text() + ")");
        return std::nullopt;
      }
      if (!bounded(v, path, *s)) return std::nullopt;
      return glm::vec3(*s);
    }
    if (!v.is(Type::Array)) {
      wrong_type(v, path, "a number or an array [x, y, z]");
      return std::nullopt;
    }
    float s[3];
    if (!numbers(v, path, 3, s, "[x, y, z]")) return std::nullopt;
    bool ok = true;
    for (std::size_t i = 0; i < 3; ++i) {
      if (s[i] <= 0.0f) {
        error(v.item(i).pos(), index(path, i), "must be greater than 0 (got " + v.item(i).text() + ")");
        ok = false;
      } else {
        ok = bounded(v.item(i), index(path, i), s[i]) && ok;
      }
    }
    if (!ok) return std::nullopt;
    return glm::vec3(s[0], s[1], s[2]);
  }

  std::optional<math::Quat> rotation(const Value& v, const std::string& path) {
    if (!object(v, path, {"axis", "degrees", "quaternion"})) return std::nullopt;
    const bool has_q = v.find("quaternion").has_value();
    const bool has_axis = v.find("axis").has_value() || v.find("degrees").has_value();
    if (has_q && has_axis) {
      error(v.pos(), path, "give either 'quaternion' or 'axis' and 'degrees', not both");
      return std::nullopt;
    }
    if (!has_q && !has_axis) {
      error(v.pos(), path, "missing 'quaternion', or 'axis' and 'degrees'");
      return std::nullopt;
    }
    return has_q ? quaternion(v.find("quaternion")->value, join(path, "quaternion")) : axis_angle(v, path);
  }

  std::optional<math::Quat> axis_angle(const Value& v, const std::string& path) {
    const std::optional<Value> axis_v = required(v, path, "axis");
    const std::optional<Value> deg_v = required(v, path, "degrees");
    float a[3];
    const bool axis_ok = axis_v && numbers(*axis_v, join(path, "axis"), 3, a, "[x, y, z]");
    const std::optional<float> deg = deg_v ? number(*deg_v, join(path, "degrees")) : std::nullopt;
    if (!axis_ok) return std::nullopt;
    const glm::vec3 axis(a[0], a[1], a[2]);
    const float len = glm::length(axis);
    if (!(len > 0.0f) || !std::isfinite(len)) {
      error(axis_v->pos(), join(path, "axis"),
            len > 0.0f ? "is too long to normalize" : "must not be the zero vector");
      return std::nullopt;
    }
    if (!deg) return std::nullopt;
    const float degrees = deg.value();
    if (std::fabs(degrees) > kMaxDegrees) {
      error(deg_v->pos(), join(path, "degrees"),
            deg_v->text() + " is too large (at most " + fmt(kMaxDegrees) + " in magnitude)");
      return std::nullopt;
    }
    try {
      // Same degree conversion as anim::default_clip(), so skull.json reproduces it bit for bit.
      return math::from_axis_angle(axis, degrees * std::numbers::pi_v<float> / 180.0f);
    } catch (const std::domain_error& e) {
      error(axis_v->pos(), join(path, "axis"), e.what());
      return std::nullopt;
    }
  }

  std::optional<math::Quat> quaternion(const Value& v, const std::string& path) {
    float c[4];
    if (!numbers(v, path, 4, c, "[x, y, z, w]")) return std::nullopt;
    const double n =
        std::sqrt(double(c[0]) * c[0] + double(c[1]) * c[1] + double(c[2]) * c[2] + double(c[3]) * c[3]);
    if (n == 0.0) {
      error(v.pos(), path, "must not be zero (a rotation quaternion has length 1)");
      return std::nullopt;
    }
    const double dev = std::fabs(n - 1.0);
    if (dev > kQuatWarn) {
      error(v.pos(), path,
            "must have length 1, got " + fmt(n) + " (normalize it, or give 'axis' and 'degrees' instead)");
      return std::nullopt;
    }
    math::Quat q{c[0], c[1], c[2], c[3]};
    if (dev > kQuatSilent) {
      warning(v.pos(), path, "has length " + fmt(n) + ", not 1; normalized");
      q = math::Quat{float(c[0] / n), float(c[1] / n), float(c[2] / n), float(c[3] / n)};
    }
    return q;
  }

  std::optional<anim::Interpolation> interpolation(const Value& v, const std::string& path) {
    if (!v.is(Type::String)) {
      wrong_type(v, path, "a string");
      return std::nullopt;
    }
    if (const std::optional<anim::Interpolation> m = anim::interpolation_from_word(v.text())) return m;
    std::string msg = "unknown interpolation " + in_quotes(v.text());
    const std::string guess = closest_match(v.text(), {"linear", "step", "cubic"});
    if (!guess.empty()) msg += " (did you mean " + in_quotes(guess) + "?)";
    if (lowercase(v.text()) == "cubicspline")
      msg +=
          " (glTF's CUBICSPLINE takes explicit tangents, which keyframes do not have: 'cubic' takes "
          "them from the neighbouring keys)";
    error(v.pos(), path, msg + "; expected 'linear', 'step' or 'cubic'");
    return std::nullopt;
  }

  // The previous valid key time, for the strictly-increasing rule.
  struct PrevTime {
    std::size_t index;
    float value;
    Value v;
  };

  // Key i's time: a number, not negative, greater than the previous valid key's time. `prev` becomes
  // this key when its time is usable for the next key's check.
  std::optional<float> key_time(const Value& t, const std::string& path, std::optional<PrevTime>& prev,
                                std::size_t i) {
    const std::optional<float> time = number(t, path);
    if (!time) return std::nullopt;
    if (*time < 0.0f) {
      error(t.pos(), path, "must not be negative (got " + t.text() + ")");
      return std::nullopt;
    }
    const std::optional<PrevTime> before = std::exchange(prev, PrevTime{i, *time, t});
    if (before && *time <= before->value) {
      const std::string other = index("keyframes", before->index) + ".time";
      std::string msg = "must be greater than " + other + " (" + t.text() + " <= " + before->v.text() + ")";
      if (t.number() > before->v.number()) msg += " at 32-bit float precision";
      error(t.pos(), path, msg);
      return std::nullopt;
    }
    return time;
  }

  std::optional<glm::vec3> translation(const Value& t, const std::string& path) {
    float c[3];
    bool ok = numbers(t, path, 3, c, "[x, y, z]");
    if (ok)
      for (std::size_t i = 0; i < 3; ++i) ok = bounded(t.item(i), index(path, i), c[i]) && ok;
    if (!ok) return std::nullopt;
    return glm::vec3(c[0], c[1], c[2]);
  }

  // Reads field `name` of `obj` with `read(value, path)` into `out`. False when it is missing (and
  // `name` is required) or `read` found it invalid; an absent optional field leaves `out` as it is.
  template <typename T, typename Read>
  bool field(const Value& obj, const std::string& path, std::string_view name, T& out, Read&& read,
             bool is_required = true) {
    std::optional<Value> f;
    if (is_required) {
      f = required(obj, path, name);
    } else if (const std::optional<json::Member> m = obj.find(name)) {
      f = m->value;
    } else {
      return true;
    }
    if (!f) return false;
    const std::optional<T> value = read(*f, join(path, name));
    if (value) out = *value;
    return value.has_value();
  }

  std::optional<anim::Keyframe> key(const Value& v, const std::string& path, std::optional<PrevTime>& prev,
                                    std::size_t i) {
    if (!object(v, path, {"time", "translation", "scale", "rotation", "interpolation"})) return std::nullopt;
    anim::Keyframe k;
    bool ok = field(v, path, "time", k.time,
                    [&](const Value& t, const std::string& p) { return key_time(t, p, prev, i); });
    ok = field(v, path, "translation", k.translation, std::bind_front(&Validator::translation, this)) && ok;
    ok = field(v, path, "scale", k.scale, std::bind_front(&Validator::scale, this)) && ok;
    ok = field(v, path, "rotation", k.rotation, std::bind_front(&Validator::rotation, this)) && ok;
    ok = field(v, path, "interpolation", k.interpolation, std::bind_front(&Validator::interpolation, this),
               false) &&
         ok;
    if (!ok) return std::nullopt;
    return k;
  }

  std::optional<anim::Clip> document(const Value& root) {
    if (!root.is(Type::Object)) {
      wrong_type(root, "", "an object");
      return std::nullopt;
    }
    // The version comes first: another version may have other fields and rules, so stop rather than
    // report misleading errors.
    if (const std::optional<Value> ver = required(root, "", "version")) {
      if (!ver->is(Type::Number)) {
        wrong_type(*ver, "version", "a number");
      } else if (ver->out_of_range() || ver->number() != kKeyframesFormatVersion) {
        error(ver->pos(), "version",
              "unsupported version " + ver->text() + " (this program reads version " +
                  std::to_string(kKeyframesFormatVersion) + ")");
        return std::nullopt;
      }
    }
    object(root, "", {"version", "loop", "keyframes"});
    bool loop = true;
    if (const std::optional<json::Member> m = root.find("loop")) {
      if (m->value.is(Type::Boolean)) {
        loop = m->value.boolean();
      } else {
        wrong_type(m->value, "loop", "true or false");
      }
    }
    const std::optional<Value> keys_v = required(root, "", "keyframes");
    if (!keys_v) return std::nullopt;
    if (!keys_v->is(Type::Array)) {
      wrong_type(*keys_v, "keyframes", "an array");
      return std::nullopt;
    }
    if (keys_v->items().empty()) {
      error(keys_v->pos(), "keyframes", "must not be empty (give at least one keyframe)");
      return std::nullopt;
    }
    // Not reserved by the item count: `[0, 0, ...]` has 2 bytes per item and a Keyframe 48.
    std::vector<anim::Keyframe> keys;
    std::optional<PrevTime> prev;
    std::size_t i = 0;
    for (const Value item : keys_v->items()) {
      std::optional<anim::Keyframe> k = key(item, index("keyframes", i), prev, i);
      ++i;
      if (k) keys.push_back(*k);
    }
    if (failed()) return std::nullopt;
    try {
      return anim::Clip::build(std::move(keys), loop);
    } catch (const anim::ClipError& e) {
      // A cubic key's tangent needs its neighbours, so build() checks it (naming the key): point at
      // that key's "interpolation". Every other rule is checked above; for them this is a safety net.
      Position at = keys_v->pos();
      if (e.index && *e.index < keys_v->size()) {
        const Value key = keys_v->item(*e.index);
        const std::optional<json::Member> m = key.find("interpolation");
        at = m ? m->value.pos() : key.pos();
      }
      error(at, "", e.what());
      return std::nullopt;
    }
  }

 private:
  std::string file_;
  std::vector<Diagnostic> ds_;
  std::size_t errors_ = 0;
  std::size_t warnings_ = 0;
};

}  // namespace

LoadResult parse_keyframes(std::string_view text, std::string file_name) {
  LoadResult r;
  // Refuse by shape before building anything: only an object can be a keyframes document.
  json::Position lead;
  if (const std::optional<json::Type> t = json::leading_type(text, lead); t && *t != json::Type::Object) {
    r.diagnostics.push_back({std::move(file_name), lead.line, lead.column, "",
                             std::string("must be an object, got ") + json::type_name(*t), false});
    return r;
  }
  const json::ParseResult parsed = json::parse(text);
  if (parsed.error) {
    r.diagnostics.push_back(
        {file_name, parsed.error->pos.line, parsed.error->pos.column, "", parsed.error->message, false});
    return r;
  }
  Validator v(std::move(file_name));
  try {
    r.clip = v.document(parsed.document->root());
  } catch (const TooManyErrors&) {
  }
  r.diagnostics = v.take();
  if (has_errors(r.diagnostics)) r.clip.reset();
  return r;
}

}  // namespace qs::io
