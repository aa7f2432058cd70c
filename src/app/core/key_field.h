// The keyframe editor's fields by name ("time", "translation.x", "scale", "quaternion.w", ...): the
// script hook's focus= and edit= steps name them, and the overlay finds the widget to focus by them.
// Setting a field is the editor's own rule, so a scripted edit is exactly what typing does.
#pragma once

#include <optional>
#include <string_view>

#include "io/keyframes_authored.h"
#include "math/quat.h"

namespace qs::app {

enum class KeyField {
  kTime,
  kTranslationX,
  kTranslationY,
  kTranslationZ,
  kScale,  // the uniform scale: all three components
  kScaleX,
  kScaleY,
  kScaleZ,
  kAxisX,
  kAxisY,
  kAxisZ,
  kDegrees,
  kQuaternionX,
  kQuaternionY,
  kQuaternionZ,
  kQuaternionW,
};

// "time", "translation.x|y|z", "scale", "scale.x|y|z", "axis.x|y|z", "degrees", "quaternion.x|y|z|w".
const char* key_field_name(KeyField f);
std::optional<KeyField> key_field_from_name(std::string_view name);

// The script hook's focus= (no value) and edit= requests, for the overlay and the editor to act on.
struct FieldRequest {
  int key = 0;  // the row
  KeyField field = KeyField::kTime;
  float value = 0.0f;  // edit= only
};

// Which widget of the editor shows `f`, and its component: the overlay puts the keyboard focus there.
enum class FieldWidget { kTime, kTranslation, kScale, kScaleXyz, kAxis, kDegrees, kQuaternion };
struct FieldSpot {
  FieldWidget widget;
  int component = 0;
};
FieldSpot field_spot(KeyField f);

// `row` with `f` set to `v`, as typing it would. The quaternion fields start from `q` (the key's
// rotation), set the component, renormalize and write axis + degrees (the row's form); kScale sets all
// three components. False (row unchanged) for a value that is not finite or a quaternion of length 0.
bool set_key_field(io::KeyFields& row, math::Quat q, KeyField f, float v);

}  // namespace qs::app
