// Writer for the keyframes format: one key per few lines, quaternion rotations, %.9g numbers (nine
// significant digits are enough for any float to read back bit-identical), with base/json_write.h.
#include <stdexcept>
#include <string>

#include "base/json_write.h"
#include "io/keyframes_json.h"

namespace qs::io {
namespace {

using base::json::num;
using base::json::numbers;

}  // namespace

std::string to_json(const anim::Clip& clip) {
  if (clip.keys().empty() && !clip.empty())
    throw std::invalid_argument(
        "this clip cannot be written as keyframes JSON: its tracks have different key times or cubic-spline "
        "segments (export it as glTF instead)");
  std::string out;
  out += "{\n  \"version\": " + std::to_string(kKeyframesFormatVersion) + ",\n";
  out += std::string("  \"loop\": ") + base::json::boolean(clip.loop()) + ",\n";
  out += "  \"keyframes\": [";
  const auto keys = clip.keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const anim::Keyframe& k = keys[i];
    out += i == 0 ? "\n" : ",\n";
    // A key's fields on three lines, as base::json::object writes them but for the line breaks.
    out += "    {\"time\": " + num(k.time) +
           ", \"interpolation\": " + base::json::str(anim::interpolation_word(k.interpolation));
    out += ",\n     \"translation\": " + numbers({k.translation.x, k.translation.y, k.translation.z});
    out += ", \"scale\": " + numbers({k.scale.x, k.scale.y, k.scale.z});
    out += ",\n     \"rotation\": " +
           base::json::object(
               {{"quaternion", numbers({k.rotation.x, k.rotation.y, k.rotation.z, k.rotation.w})}});
    out += "}";
  }
  out += keys.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace qs::io
