// Writer for the keyframes format: one key per few lines, quaternion rotations, %.9g numbers (nine
// significant digits are enough for any float to read back bit-identical).
#include <charconv>
#include <stdexcept>
#include <string>

#include "io/keyframes_json.h"

namespace qs::io {

namespace {

// to_chars(general, 9) is printf's %.9g in the "C" locale; snprintf would follow LC_NUMERIC and write
// "0,5" (invalid JSON) in a process that has called setlocale(LC_ALL, "") for a German user.
void num(std::string& out, float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<double>(v), std::chars_format::general, 9);
  out.append(buf, r.ptr);
}

void vec(std::string& out, std::initializer_list<float> vs) {
  out += '[';
  bool first = true;
  for (float v : vs) {
    if (!first) out += ", ";
    first = false;
    num(out, v);
  }
  out += ']';
}

}  // namespace

std::string to_json(const anim::Clip& clip) {
  if (clip.keys().empty() && !clip.empty())
    throw std::invalid_argument(
        "this clip cannot be written as keyframes JSON: its tracks have different key times or cubic-spline "
        "segments (export it as glTF instead)");
  std::string out;
  out += "{\n  \"version\": " + std::to_string(kKeyframesFormatVersion) + ",\n";
  out += std::string("  \"loop\": ") + (clip.loop() ? "true" : "false") + ",\n";
  out += "  \"keyframes\": [";
  const auto keys = clip.keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const anim::Keyframe& k = keys[i];
    out += i == 0 ? "\n" : ",\n";
    out += "    {\"time\": ";
    num(out, k.time);
    out += ", \"interpolation\": ";
    out += k.interpolation == anim::Interpolation::Step    ? "\"step\""
           : k.interpolation == anim::Interpolation::Cubic ? "\"cubic\""
                                                           : "\"linear\"";
    out += ",\n     \"translation\": ";
    vec(out, {k.translation.x, k.translation.y, k.translation.z});
    out += ", \"scale\": ";
    vec(out, {k.scale.x, k.scale.y, k.scale.z});
    out += ",\n     \"rotation\": {\"quaternion\": ";
    vec(out, {k.rotation.x, k.rotation.y, k.rotation.z, k.rotation.w});
    out += "}}";
  }
  out += keys.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace qs::io
