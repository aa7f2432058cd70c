// The GLB writer: JSON with nlohmann::ordered_json, one BIN chunk with every accessor's data in its own
// bufferView, 4-byte aligned (layout and rules in gltf_export.h).
#include "assets/gltf_export.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <glm/geometric.hpp>

#include "anim/handedness.h"
#include "assets/gltf_anim_data.h"
#include "base/atomic_file.h"

namespace qs::assets {
namespace {

using json = nlohmann::ordered_json;

constexpr int kFloat = 5126, kUint = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

// A SQUAD rotation segment is exported as slerped samples (glTF has no SQUAD), split until slerp between
// them is within this many radians of SQUAD in the middle of every piece (0.03°; a piece's worst error
// is near its middle) ...
constexpr double kSquadTolerance = 5e-4;
// ... or into this many pieces, whichever comes first (the bundled clip made cubic needs 32 to 64).
constexpr std::size_t kMaxSquadPieces = 256;

// float → JSON number that reads back as the same float (exact as a double).
json num(float v) {
  return json(double(v));
}

class GlbBuilder {
 public:
  // A bufferView (with `target` for vertex and index data, none for animation data) and an accessor on it.
  int accessor(const void* data, std::size_t count, int component, const char* type, std::size_t comps,
               int target, json min = nullptr, json max = nullptr) {
    while (bin_.size() % 4) bin_ += '\0';
    const std::size_t offset = bin_.size(), bytes = count * comps * 4;
    bin_.append(static_cast<const char*>(data), bytes);
    json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}};
    if (target) view["target"] = target;
    views_.push_back(std::move(view));
    json acc = {
        {"bufferView", views_.size() - 1}, {"componentType", component}, {"count", count}, {"type", type}};
    if (!min.is_null()) acc["min"] = std::move(min);
    if (!max.is_null()) acc["max"] = std::move(max);
    accessors_.push_back(std::move(acc));
    return int(accessors_.size() - 1);
  }

  std::string glb(json doc) {
    while (bin_.size() % 4) bin_ += '\0';
    doc["accessors"] = std::move(accessors_);
    doc["bufferViews"] = std::move(views_);
    doc["buffers"] = json::array({{{"byteLength", bin_.size()}}});
    std::string text = doc.dump();
    while (text.size() % 4) text += ' ';
    std::string out = "glTF";
    u32(out, 2);
    u32(out, std::uint32_t(12 + 8 + text.size() + 8 + bin_.size()));
    u32(out, std::uint32_t(text.size()));
    out += "JSON" + text;
    u32(out, std::uint32_t(bin_.size()));
    out += std::string("BIN\0", 4) + bin_;
    return out;
  }

 private:
  static void u32(std::string& s, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) s += char((v >> (8 * i)) & 0xFF);
  }
  std::string bin_;
  json accessors_ = json::array(), views_ = json::array();
};

// x moved by k floats (k < 0: toward −∞).
float ulps(float x, int k) {
  for (; k > 0; --k) x = std::nextafter(x, INFINITY);
  for (; k < 0; ++k) x = std::nextafter(x, -INFINITY);
  return x;
}

// A normal to write for `n`, so that load_gltf, which normalizes every normal it reads (repair_normals:
// glm::normalize), gets `n` back exactly. Normalizing is not idempotent in float — n·(1/√(n·n)) moves a
// component by an ulp when n·n does not round to 1 — so a unit normal written as it is can come back an
// ulp off, and the export would render (slightly) unlike the mesh it came from. Tries n, then vectors
// within 4 ulps per component; keeps n when none normalizes to it.
glm::vec3 normal_to_write(glm::vec3 n) {
  if (glm::normalize(n) == n) return n;
  for (int r = 1; r <= 4; ++r)
    for (int dx = -r; dx <= r; ++dx)
      for (int dy = -r; dy <= r; ++dy)
        for (int dz = -r; dz <= r; ++dz) {
          if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != r) continue;  // tried at r − 1
          const glm::vec3 w(ulps(n.x, dx), ulps(n.y, dy), ulps(n.z, dz));
          if (glm::normalize(w) == n) return w;
        }
  return n;
}

json primitive(GlbBuilder& b, const Mesh& mesh) {
  if (mesh.positions.empty() || mesh.indices.empty())
    throw std::invalid_argument("export: the mesh has no triangles");
  if (mesh.normals.size() != mesh.positions.size())
    throw std::invalid_argument("export: the mesh needs one normal per vertex");
  glm::vec3 lo = mesh.positions[0], hi = mesh.positions[0];
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const std::size_t n = mesh.positions.size();
  json attrs;
  attrs["POSITION"] = b.accessor(mesh.positions.data(), n, kFloat, "VEC3", 3, kArrayBuffer,
                                 {num(lo.x), num(lo.y), num(lo.z)}, {num(hi.x), num(hi.y), num(hi.z)});
  std::vector<glm::vec3> normals(mesh.normals.size());
  std::transform(mesh.normals.begin(), mesh.normals.end(), normals.begin(), normal_to_write);
  attrs["NORMAL"] = b.accessor(normals.data(), n, kFloat, "VEC3", 3, kArrayBuffer);
  if (mesh.uvs.size() == n)
    attrs["TEXCOORD_0"] = b.accessor(mesh.uvs.data(), n, kFloat, "VEC2", 2, kArrayBuffer);
  const int indices =
      b.accessor(mesh.indices.data(), mesh.indices.size(), kUint, "SCALAR", 1, kElementArrayBuffer);
  return {{"attributes", std::move(attrs)}, {"indices", indices}, {"material", 0}, {"mode", 4}};
}

json material(const ExportMaterial& m) {
  json pbr = {{"baseColorFactor",
               {num(m.base_color.r), num(m.base_color.g), num(m.base_color.b), num(m.base_color.a)}},
              {"metallicFactor", num(m.metallic)},
              {"roughnessFactor", num(m.roughness)}};
  return {
      {"name", m.name},
      {"pbrMetallicRoughness", std::move(pbr)},
      {"extras",
       {{"quatskull", {{"fresnel_r0", {num(m.fresnel_r0.x), num(m.fresnel_r0.y), num(m.fresnel_r0.z)}}}}}}};
}

// One track as glTF keys: times, flat output floats (3x per key for CUBICSPLINE) and the interpolation.
struct Written {
  std::vector<float> times, out;
  const char* interpolation = "LINEAR";
};

void put(std::vector<float>& out, const glm::vec3& v) {
  out.insert(out.end(), {v.x, v.y, v.z});
}
void put(std::vector<float>& out, const math::Quat& q) {
  out.insert(out.end(), {q.x, q.y, q.z, q.w});
}

// A linear segment inside a CUBICSPLINE sampler: the Hermite curve with both tangents the segment's slope
// (p1 − p0)/d is the straight line at constant speed, i.e. the linear segment itself.
template <typename T>
void linear_as_cubic(anim::Track<T>& tr) {
  for (std::size_t i = 0; i + 1 < tr.size(); ++i) {
    if (tr.interpolation[i] != anim::Interpolation::Linear) continue;
    const T slope = (tr.values[i + 1] - tr.values[i]) / (tr.times[i + 1] - tr.times[i]);
    tr.out_tangents[i] = tr.in_tangents[i + 1] = slope;
    tr.interpolation[i] = anim::Interpolation::CubicSpline;
  }
}

// `keyframes`: the track comes from a keyframe list, whose "cubic" keys may sit next to linear ones.
template <typename T>
Written written(anim::Track<T> tr, const T& identity, float start, const char* label, bool keyframes) {
  Written w;
  if (tr.empty()) {
    w.times = {start};
    put(w.out, identity);
    return w;
  }
  bool step = false, linear = false, cubic = false;
  for (std::size_t i = 0; i + 1 < tr.size(); ++i) {
    step = step || tr.interpolation[i] == anim::Interpolation::Step;
    linear = linear || tr.interpolation[i] == anim::Interpolation::Linear;
    cubic = cubic || tr.interpolation[i] == anim::Interpolation::CubicSpline;
  }
  if constexpr (!std::is_same_v<T, math::Quat>) {  // a keyframe clip's rotation has no CUBICSPLINE
    if (cubic && linear && keyframes) {  // "cubic" and "linear" keys: all CUBICSPLINE, the same curves
      linear_as_cubic(tr);
      linear = false;
    }
  }
  if (cubic && (step || linear))
    throw std::invalid_argument(
        std::string("export: the ") + label +
        " track mixes CUBICSPLINE with other interpolations, which one glTF sampler cannot hold" +
        (keyframes ? " (keyframes that mix \"cubic\" and \"step\")" : ""));
  w.interpolation = cubic ? "CUBICSPLINE" : step && !linear ? "STEP" : "LINEAR";
  for (std::size_t i = 0; i < tr.size(); ++i) {
    w.times.push_back(tr.times[i]);
    if (cubic) put(w.out, tr.in_tangents[i]);
    put(w.out, tr.values[i]);
    if (cubic) put(w.out, tr.out_tangents[i]);
    // A STEP segment in a LINEAR sampler: hold the value until one float step before the next key.
    if (linear && step && i + 1 < tr.size() && tr.interpolation[i] == anim::Interpolation::Step) {
      const float hold = std::nextafter(tr.times[i + 1], -INFINITY);
      if (hold > tr.times[i] && std::isfinite(1.0f / (tr.times[i + 1] - hold))) {
        w.times.push_back(hold);
        put(w.out, tr.values[i]);
      }
    }
  }
  return w;
}

// The angle of the rotation from p to q (unit quaternions): 4·asin(‖q − p‖/2) with q on p's side,
// well conditioned near 0 where 2·acos|p·q| is not.
double rotation_angle(math::Quat p, math::Quat q) {
  if (math::dot(p, q) < 0.0f) q = math::scale(q, -1.0f);
  return 4.0 * std::asin(std::min(1.0, 0.5 * double(math::norm(math::sub(q, p)))));
}

// How many LINEAR pieces stand for the SQUAD segment [t0, t1]: the fewest (a power of two, at most
// kMaxSquadPieces) for which slerp between the samples stays within kSquadTolerance of SQUAD at every
// piece's middle.
std::size_t squad_pieces(const anim::Clip& clip, float t0, float t1) {
  std::size_t n = 1;
  for (; n < kMaxSquadPieces; n *= 2) {
    double worst = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const float a = t0 + (t1 - t0) * float(k) / float(n), b = t0 + (t1 - t0) * float(k + 1) / float(n);
      const math::Quat between = math::slerp(clip.sample(a).rotation, clip.sample(b).rotation, 0.5f);
      worst = std::max(worst, rotation_angle(between, clip.sample(0.5f * (a + b)).rotation));
    }
    if (worst <= kSquadTolerance) break;
  }
  return n;
}

// The rotation track with its SQUAD (Cubic) segments replaced by slerped (LINEAR) samples of the clip:
// glTF has no SQUAD. The keys themselves stay exactly as they are.
anim::QuatTrack sampled_rotation(const anim::Clip& clip) {
  const anim::QuatTrack& r = clip.tracks().rotation;
  if (!r.has(anim::Interpolation::Cubic)) return r;
  anim::QuatTrack out;
  for (std::size_t i = 0; i < r.size(); ++i) {
    out.times.push_back(r.times[i]);
    out.values.push_back(r.values[i]);
    const bool cubic = i + 1 < r.size() && r.interpolation[i] == anim::Interpolation::Cubic;
    out.interpolation.push_back(cubic ? anim::Interpolation::Linear : r.interpolation[i]);
    if (!cubic) continue;
    const std::size_t n = squad_pieces(clip, r.times[i], r.times[i + 1]);
    for (std::size_t k = 1; k < n; ++k) {
      const float t = r.times[i] + (r.times[i + 1] - r.times[i]) * float(k) / float(n);
      if (!(t > out.times.back() && t < r.times[i + 1])) continue;  // segments too short to split
      out.times.push_back(t);
      out.values.push_back(clip.sample(t).rotation);
      out.interpolation.push_back(anim::Interpolation::Linear);
    }
  }
  return out;
}

json animation(GlbBuilder& b, const anim::Clip& clip, const ExportNames& names,
               std::string_view keyframes_json) {
  anim::Tracks book = clip.tracks();
  book.rotation = sampled_rotation(clip);
  const anim::Tracks t = anim::switch_handedness(std::move(book));
  const float start = clip.start_time();
  const bool keyframes = !clip.keys().empty();
  const Written w[3] = {written(t.translation, glm::vec3(0.0f), start, "translation", keyframes),
                        written(t.rotation, math::identity(), start, "rotation", keyframes),
                        written(t.scale, glm::vec3(1.0f), start, "scale", keyframes)};
  json samplers = json::array(), channels = json::array();
  std::vector<std::pair<const std::vector<float>*, int>> inputs;  // equal time lists share one accessor
  for (int p = 0; p < 3; ++p) {
    int input = -1;
    for (const auto& [times, acc] : inputs)
      if (*times == w[p].times) input = acc;
    if (input < 0) {
      input = b.accessor(w[p].times.data(), w[p].times.size(), kFloat, "SCALAR", 1, 0,
                         {num(w[p].times.front())}, {num(w[p].times.back())});
      inputs.emplace_back(&w[p].times, input);
    }
    const std::size_t comps = p == 1 ? 4 : 3;
    const int output =
        b.accessor(w[p].out.data(), w[p].out.size() / comps, kFloat, p == 1 ? "VEC4" : "VEC3", comps, 0);
    samplers.push_back({{"input", input}, {"interpolation", w[p].interpolation}, {"output", output}});
    channels.push_back({{"sampler", p}, {"target", {{"node", 0}, {"path", anim::path_name(anim::Path(p))}}}});
  }
  json extras = gltf_anim::make_extras(clip, keyframes_json);
  return {{"name", names.animation},
          {"channels", std::move(channels)},
          {"samplers", std::move(samplers)},
          {"extras", json::parse(extras.dump())}};
}

}  // namespace

std::string export_glb_bytes(const Mesh& mesh, const ExportMaterial& mat, const anim::Clip& clip,
                             const ExportNames& names, std::string_view keyframes_json) {
  if (clip.empty()) throw std::invalid_argument("export: the clip has no keys");
  GlbBuilder b;
  json doc;
  doc["asset"] = {{"version", "2.0"}, {"generator", names.generator}};
  doc["scene"] = 0;
  doc["scenes"] = json::array({{{"nodes", {0}}}});
  const json mirror = {1.0, 1.0, -1.0};
  doc["nodes"] = json::array({{{"name", names.node}, {"children", {1}}, {"scale", mirror}},
                              {{"name", names.node + " mesh (book axes)"}, {"mesh", 0}, {"scale", mirror}}});
  doc["meshes"] = json::array({{{"name", names.node}, {"primitives", json::array({primitive(b, mesh)})}}});
  doc["materials"] = json::array({material(mat)});
  doc["animations"] = json::array({animation(b, clip, names, keyframes_json)});
  return b.glb(std::move(doc));
}

void export_glb(const std::filesystem::path& path, const Mesh& mesh, const ExportMaterial& material,
                const anim::Clip& clip, const ExportNames& names, std::string_view keyframes_json) {
  base::write_file_atomically(path, export_glb_bytes(mesh, material, clip, names, keyframes_json),
                              base::Sync::Durable);
}

}  // namespace qs::assets
