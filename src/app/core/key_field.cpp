#include "app/core/key_field.h"

#include <array>
#include <cmath>
#include <utility>

#include "app/core/quat_display.h"

namespace qs::app {

namespace {
constexpr std::array<std::pair<KeyField, const char*>, 16> kFieldNames = {{
    {KeyField::kTime, "time"},
    {KeyField::kTranslationX, "translation.x"},
    {KeyField::kTranslationY, "translation.y"},
    {KeyField::kTranslationZ, "translation.z"},
    {KeyField::kScale, "scale"},
    {KeyField::kScaleX, "scale.x"},
    {KeyField::kScaleY, "scale.y"},
    {KeyField::kScaleZ, "scale.z"},
    {KeyField::kAxisX, "axis.x"},
    {KeyField::kAxisY, "axis.y"},
    {KeyField::kAxisZ, "axis.z"},
    {KeyField::kDegrees, "degrees"},
    {KeyField::kQuaternionX, "quaternion.x"},
    {KeyField::kQuaternionY, "quaternion.y"},
    {KeyField::kQuaternionZ, "quaternion.z"},
    {KeyField::kQuaternionW, "quaternion.w"},
}};

// The enum's order groups each vector's components: x, y, z (w) follow their first one.
int component(KeyField f, KeyField first) {
  return static_cast<int>(f) - static_cast<int>(first);
}
}  // namespace

const char* key_field_name(KeyField f) {
  for (const auto& [field, name] : kFieldNames)
    if (field == f) return name;
  return "";
}

std::optional<KeyField> key_field_from_name(std::string_view name) {
  for (const auto& [field, n] : kFieldNames)
    if (name == n) return field;
  return std::nullopt;
}

FieldSpot field_spot(KeyField f) {
  if (f == KeyField::kTime) return {FieldWidget::kTime};
  if (f <= KeyField::kTranslationZ) return {FieldWidget::kTranslation, component(f, KeyField::kTranslationX)};
  if (f == KeyField::kScale) return {FieldWidget::kScale};
  if (f <= KeyField::kScaleZ) return {FieldWidget::kScaleXyz, component(f, KeyField::kScaleX)};
  if (f <= KeyField::kAxisZ) return {FieldWidget::kAxis, component(f, KeyField::kAxisX)};
  if (f == KeyField::kDegrees) return {FieldWidget::kDegrees};
  return {FieldWidget::kQuaternion, component(f, KeyField::kQuaternionX)};
}

bool set_key_field(io::KeyFields& row, math::Quat q, KeyField f, float v) {
  if (!std::isfinite(v)) return false;
  const FieldSpot at = field_spot(f);
  switch (at.widget) {
    case FieldWidget::kTime:
      row.time = v;
      return true;
    case FieldWidget::kTranslation:
      row.translation[at.component] = v;
      return true;
    case FieldWidget::kScale:
      row.scale = glm::vec3(v);
      return true;
    case FieldWidget::kScaleXyz:
      row.scale[at.component] = v;
      return true;
    case FieldWidget::kAxis:
      row.axis[at.component] = v;
      return true;
    case FieldWidget::kDegrees:
      row.degrees = v;
      return true;
    case FieldWidget::kQuaternion:
      break;
  }
  float c[4] = {q.x, q.y, q.z, q.w};
  c[at.component] = v;
  q = {c[0], c[1], c[2], c[3]};
  if (!(math::norm(q) > 1e-6f)) return false;
  const AxisDegrees a = axis_degrees(math::normalize(q));
  row.axis = a.axis;
  row.degrees = a.degrees;
  return true;
}

}  // namespace qs::app
