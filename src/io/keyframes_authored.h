// Keyframes as the author wrote them: each key's fields in its own form (axis + degrees or a quaternion,
// one number or [x, y, z] for scale, interpolation given or left to the default) and where each value's
// text lies, so that an editor writes changes back touching only the values that changed. An unchanged
// file is written back byte for byte; a changed value keeps its form (axis + degrees stays axis +
// degrees) and is written as the shortest float that reads back exactly (never "-0").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "anim/keyframe.h"

namespace qs::io {

// One key as an editor shows it: rotation as axis + degrees.
struct KeyFields {
  float time = 0.0f;
  glm::vec3 translation{0.0f};
  glm::vec3 scale{1.0f};
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  float degrees = 0.0f;
  // How the segment from this key on is interpolated: linear, step or cubic (the file's words).
  anim::Interpolation interpolation = anim::Interpolation::Linear;
};

struct Span {  // byte offsets into AuthoredFile::text, [begin, end); empty when the value is absent
  std::size_t begin = 0, end = 0;
  bool empty() const { return begin == end; }
};

struct AuthoredKey {
  KeyFields fields;            // as written: the axis and degrees the author gave, not re-derived
  bool axis_degrees = false;   // rotation given as axis + degrees (else as a quaternion)
  bool uniform_scale = false;  // scale given as one number
  Span whole;                  // the key's {...}
  Span time, translation, scale, rotation, interpolation, axis, degrees;
};

struct AuthoredFile {
  std::string text;
  bool loop = true;
  Span loop_value;                // empty when "loop" is absent (it defaults to true)
  std::size_t keyframes_key = 0;  // offset of the "keyframes" member's name
  std::vector<AuthoredKey> keys;
};

// The author's forms of a text that parse_keyframes accepts; nullopt for any other text (or a key list
// that is empty), where a caller falls back to to_json.
std::optional<AuthoredFile> read_authored(std::string text);

// The text for `keys` and `loop`. origin[i] is the index into f.keys that keys[i] was read as, or -1
// for a key added since: it is written in the style of the bundled skull.json. Keys keep their order
// as given, the text between keys and around the list is the file's own.
std::string write_authored(const AuthoredFile& f, const std::vector<KeyFields>& keys,
                           const std::vector<int>& origin, bool loop);

}  // namespace qs::io
