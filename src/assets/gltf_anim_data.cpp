// The importer's raw animation list and its accessor reads (see gltf_anim_data.h).
#include "assets/gltf_anim_data.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "assets/gltf_scan.h"
#include "assets/mesh.h"
#include "base/format_number.h"

namespace qs::assets::gltf_anim {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw LoadError(name + ": " + what);
}

int index_member(const json& o, const char* key, const std::string& where, const std::string& name) {
  const auto it = o.find(key);
  if (it == o.end()) return -1;
  if (!it->is_number_integer() || it->get<long long>() < 0 ||
      it->get<long long>() > std::numeric_limits<int>::max())
    fail(name, where + "." + key + ": must be a non-negative integer index");
  return static_cast<int>(it->get<long long>());
}

RawChannel read_channel(const json& c, const std::string& where, const std::string& name) {
  if (!c.is_object()) fail(name, where + ": must be an object");
  RawChannel r;
  r.sampler = index_member(c, "sampler", where, name);
  if (r.sampler < 0) fail(name, where + ": has no sampler (expected a sampler index)");
  const auto t = c.find("target");
  if (t == c.end() || !t->is_object()) fail(name, where + ": has no target object");
  r.node = index_member(*t, "node", where + ".target", name);
  if (const auto p = t->find("path"); p != t->end() && p->is_string()) r.path = p->get<std::string>();
  if (const auto e = t->find("extensions");
      e != t->end() && e->is_object() && e->contains("KHR_animation_pointer"))
    r.pointer = true;
  if (r.path == "pointer") r.pointer = true;
  return r;
}

RawSampler read_sampler(const json& s, const std::string& where, const std::string& name) {
  if (!s.is_object()) fail(name, where + ": must be an object");
  RawSampler r;
  r.input = index_member(s, "input", where, name);
  r.output = index_member(s, "output", where, name);
  if (const auto i = s.find("interpolation"); i != s.end()) {
    if (!i->is_string()) fail(name, where + ".interpolation: must be a string");
    r.interpolation = i->get<std::string>();
  }
  return r;
}

}  // namespace

std::vector<RawAnimation> read_animations(std::string_view bytes, const std::string& name) {
  std::string error;
  std::string_view text = bytes;
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
    const std::optional<std::string_view> chunk = glb_json_chunk(bytes, error);
    if (!chunk) fail(name, error);
    text = *chunk;
  }
  const json doc = json::parse(text.begin(), text.end(), nullptr, false);
  if (doc.is_discarded() || !doc.is_object()) fail(name, "the glTF JSON is not an object");
  std::vector<RawAnimation> out;
  const auto anims = doc.find("animations");
  if (anims == doc.end()) return out;
  if (!anims->is_array()) fail(name, "animations: must be an array");
  for (std::size_t a = 0; a < anims->size(); ++a) {
    const json& an = (*anims)[a];
    const std::string where = "animations[" + std::to_string(a) + "]";
    if (!an.is_object()) fail(name, where + ": must be an object");
    RawAnimation r;
    if (const auto n = an.find("name"); n != an.end() && n->is_string()) r.name = n->get<std::string>();
    if (const auto e = an.find("extras"); e != an.end()) r.extras = *e;
    const auto channels = an.find("channels"), samplers = an.find("samplers");
    if (channels == an.end() || !channels->is_array()) fail(name, where + ".channels: must be an array");
    if (samplers == an.end() || !samplers->is_array()) fail(name, where + ".samplers: must be an array");
    for (std::size_t c = 0; c < channels->size(); ++c)
      r.channels.push_back(
          read_channel((*channels)[c], where + ".channels[" + std::to_string(c) + "]", name));
    for (std::size_t s = 0; s < samplers->size(); ++s)
      r.samplers.push_back(
          read_sampler((*samplers)[s], where + ".samplers[" + std::to_string(s) + "]", name));
    out.push_back(std::move(r));
  }
  return out;
}

// One accessor's elements inside its buffer: element i starts at data + i * stride.
struct Accessors::View {
  const unsigned char* data = nullptr;
  std::size_t count = 0, stride = 0;
  int component = 0;
  bool normalized = false;
};

namespace {

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "an unknown type";
  }
}

const char* component_name(int c) {
  switch (c) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
      return "BYTE (5120)";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return "UNSIGNED_BYTE (5121)";
    case TINYGLTF_COMPONENT_TYPE_SHORT:
      return "SHORT (5122)";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return "UNSIGNED_SHORT (5123)";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
      return "UNSIGNED_INT (5125)";
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return "FLOAT (5126)";
    default:
      return "an unknown componentType";
  }
}

using base::shortest;  // numbers in messages read back exactly

float read_float(const unsigned char* p) {
  float f;
  std::memcpy(&f, p, 4);
  return f;
}

// glTF 2.0 §3.11: normalized integers to float.
float read_normalized(const unsigned char* p, int component) {
  switch (component) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return std::fmax(float(v) / 127.0f, -1.0f);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return float(*p) / 255.0f;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return std::fmax(float(v) / 32767.0f, -1.0f);
    }
    default: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return float(v) / 65535.0f;
    }
  }
}

}  // namespace

Accessors::View Accessors::view(int index, const std::string& what, int type) const {
  const auto bad = [&](const std::string& why) { throw LoadError(what + ": " + why); };
  if (index < 0 || std::size_t(index) >= m_.accessors.size())
    bad("accessor " + std::to_string(index) + " does not exist (the file has " +
        std::to_string(m_.accessors.size()) + ")");
  const tinygltf::Accessor& a = m_.accessors[std::size_t(index)];
  const std::string acc = "accessor " + std::to_string(index);
  if (a.sparse.isSparse)
    bad(acc + " is sparse; sparse accessors are not supported (write the data out in full)");
  if (a.type != type) bad(acc + " has type " + type_name(a.type) + ", expected " + type_name(type));
  const std::size_t csize = component_size(a.componentType);
  if (csize == 0) bad(acc + " has " + component_name(a.componentType));
  if (a.bufferView < 0 || std::size_t(a.bufferView) >= m_.bufferViews.size())
    bad(acc + " has no valid bufferView (accessors without data are not supported)");
  const std::size_t elem =
      csize * std::size_t(tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(type)));
  const tinygltf::BufferView& bv = m_.bufferViews[std::size_t(a.bufferView)];
  if (bv.buffer < 0 || std::size_t(bv.buffer) >= m_.buffers.size())
    bad(acc + ": its bufferView has no valid buffer");
  const std::vector<unsigned char>& buf = m_.buffers[std::size_t(bv.buffer)].data;
  if (bv.byteOffset > buf.size() || bv.byteLength > buf.size() - bv.byteOffset)
    bad(acc + ": its bufferView reaches past the end of its buffer (is the .bin missing or short?)");
  const std::size_t stride = bv.byteStride ? bv.byteStride : elem;
  if (stride < elem) bad(acc + ": byteStride is smaller than one element");
  // The last element must end inside the view (written so that nothing overflows): this bounds the
  // count by the bytes really there, before anything is allocated from it.
  if (a.count > 0 && (a.byteOffset > bv.byteLength || elem > bv.byteLength - a.byteOffset ||
                      (a.count - 1) > (bv.byteLength - a.byteOffset - elem) / stride))
    bad(acc + " (" + std::to_string(a.count) + " elements) reaches past the end of its bufferView");
  View v;
  v.data = buf.data() + bv.byteOffset + a.byteOffset;
  v.count = a.count;
  v.stride = stride;
  v.component = a.componentType;
  v.normalized = a.normalized;
  return v;
}

std::size_t Accessors::count(int index) const {
  if (index < 0 || std::size_t(index) >= m_.accessors.size()) return 0;
  return m_.accessors[std::size_t(index)].count;
}

std::vector<float> Accessors::times(int index, const std::string& what) const {
  const View v = view(index, what, TINYGLTF_TYPE_SCALAR);
  if (v.component != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw LoadError(what + ": accessor " + std::to_string(index) + " has " + component_name(v.component) +
                    ", expected FLOAT (5126) key times");
  if (v.count == 0) throw LoadError(what + ": accessor " + std::to_string(index) + " has no key times");
  std::vector<float> t(v.count);
  for (std::size_t i = 0; i < v.count; ++i) {
    t[i] = read_float(v.data + i * v.stride);
    const std::string at = what + ": time " + std::to_string(i) + " (" + shortest(t[i]) + ")";
    if (!std::isfinite(t[i]))
      throw LoadError(what + ": time " + std::to_string(i) + " is not a finite number");
    if (i == 0 && t[i] < 0.0f) throw LoadError(at + " is negative; key times start at 0 or later");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw LoadError(at + " is not greater than time " + std::to_string(i - 1) + " (" + shortest(t[i - 1]) +
                      "); key times must strictly increase");
  }
  return t;
}

std::vector<glm::vec3> Accessors::vec3s(int index, const std::string& what) const {
  const View v = view(index, what, TINYGLTF_TYPE_VEC3);
  if (v.component != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw LoadError(what + ": accessor " + std::to_string(index) + " has " + component_name(v.component) +
                    ", expected FLOAT (5126)");
  std::vector<glm::vec3> out(v.count);
  for (std::size_t i = 0; i < v.count; ++i)
    for (int c = 0; c < 3; ++c) out[i][c] = read_float(v.data + i * v.stride + 4 * std::size_t(c));
  return out;
}

std::vector<math::Quat> Accessors::quats(int index, const std::string& what) const {
  const View v = view(index, what, TINYGLTF_TYPE_VEC4);
  const bool is_float = v.component == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool is_int =
      v.component == TINYGLTF_COMPONENT_TYPE_BYTE || v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
      v.component == TINYGLTF_COMPONENT_TYPE_SHORT || v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  if (!is_float && !(is_int && v.normalized))
    throw LoadError(what + ": accessor " + std::to_string(index) + " has " + component_name(v.component) +
                    (is_int ? " without \"normalized\": true" : "") +
                    ", expected FLOAT (5126) or normalized BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT");
  const std::size_t csize = component_size(v.component);
  std::vector<math::Quat> out(v.count);
  for (std::size_t i = 0; i < v.count; ++i) {
    float c[4];
    for (std::size_t k = 0; k < 4; ++k) {
      const unsigned char* p = v.data + i * v.stride + k * csize;
      c[k] = is_float ? read_float(p) : read_normalized(p, v.component);
    }
    out[i] = {c[0], c[1], c[2], c[3]};
  }
  return out;
}

std::size_t Accessors::checked_count(int index, const std::string& what, int type) const {
  return view(index, what, type).count;
}

namespace {

std::uint16_t read_u16(const unsigned char* p) {
  std::uint16_t v;
  std::memcpy(&v, p, 2);
  return v;
}

[[noreturn]] void wrong_component(const std::string& what, int index, int component, const char* expected) {
  throw LoadError(what + ": accessor " + std::to_string(index) + " has " + component_name(component) +
                  ", expected " + expected);
}

}  // namespace

std::vector<glm::mat4> Accessors::mat4s(int index, const std::string& what) const {
  const View v = view(index, what, TINYGLTF_TYPE_MAT4);
  if (v.component != TINYGLTF_COMPONENT_TYPE_FLOAT) wrong_component(what, index, v.component, "FLOAT (5126)");
  std::vector<glm::mat4> out(v.count);
  for (std::size_t i = 0; i < v.count; ++i)
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        out[i][c][r] = read_float(v.data + i * v.stride + 4 * std::size_t(c * 4 + r));
  return out;
}

// N floats per element, each FLOAT or a normalized UNSIGNED_BYTE / UNSIGNED_SHORT (TEXCOORD_n, WEIGHTS_n).
template <int N>
std::vector<glm::vec<N, float>> Accessors::unorm_vectors(int index, const std::string& what, int type) const {
  const View v = view(index, what, type);
  const bool is_float = v.component == TINYGLTF_COMPONENT_TYPE_FLOAT;
  const bool is_unsigned = v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                           v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
  if (!is_float && !(is_unsigned && v.normalized))
    wrong_component(what, index, v.component, "FLOAT (5126) or normalized UNSIGNED_BYTE or UNSIGNED_SHORT");
  const std::size_t csize = component_size(v.component);
  std::vector<glm::vec<N, float>> out(v.count);
  for (std::size_t i = 0; i < v.count; ++i)
    for (int k = 0; k < N; ++k) {
      const unsigned char* p = v.data + i * v.stride + std::size_t(k) * csize;
      out[i][k] = is_float ? read_float(p) : read_normalized(p, v.component);
    }
  return out;
}

std::vector<glm::vec2> Accessors::vec2s(int index, const std::string& what) const {
  return unorm_vectors<2>(index, what, TINYGLTF_TYPE_VEC2);
}

std::vector<std::array<std::uint16_t, 4>> Accessors::joints(int index, const std::string& what) const {
  const View v = view(index, what, TINYGLTF_TYPE_VEC4);
  const bool u8 = v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  if ((!u8 && v.component != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) || v.normalized)
    wrong_component(what, index, v.component,
                    "UNSIGNED_BYTE (5121) or UNSIGNED_SHORT (5123), not normalized (joint indices)");
  std::vector<std::array<std::uint16_t, 4>> out(v.count);
  for (std::size_t i = 0; i < v.count; ++i)
    for (std::size_t k = 0; k < 4; ++k) {
      const unsigned char* p = v.data + i * v.stride + k * (u8 ? 1 : 2);
      out[i][k] = u8 ? std::uint16_t(*p) : read_u16(p);
    }
  return out;
}

std::vector<glm::vec4> Accessors::weights(int index, const std::string& what) const {
  return unorm_vectors<4>(index, what, TINYGLTF_TYPE_VEC4);
}

std::vector<std::uint32_t> Accessors::indices(int index, const std::string& what) const {
  const View v = view(index, what, TINYGLTF_TYPE_SCALAR);
  if (v.component != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      v.component != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      v.component != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    wrong_component(what, index, v.component, "UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT indices");
  std::vector<std::uint32_t> out(v.count);
  for (std::size_t i = 0; i < v.count; ++i) {
    const unsigned char* p = v.data + i * v.stride;
    if (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE)
      out[i] = *p;
    else if (v.component == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
      out[i] = read_u16(p);
    else
      std::memcpy(&out[i], p, 4);
  }
  return out;
}

}  // namespace qs::assets::gltf_anim
