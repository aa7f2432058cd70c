// glTF animation import: selection of the animation and node, the node's channels read into tracks,
// the axis change, and the lossless path back from a quatskull export's extras.
#include "assets/gltf_animation.h"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <limits>
#include <optional>

#include "anim/handedness.h"
#include "assets/gltf_anim_data.h"
#include "base/format_number.h"

namespace qs::assets {
namespace {

using gltf_anim::RawAnimation;
using gltf_anim::RawChannel;

constexpr const char* kPaths[3] = {"translation", "rotation", "scale"};

using base::shortest;  // numbers in messages read back exactly

std::string named(const char* kind, std::size_t i, const std::string& name) {
  return std::string(kind) + " " + std::to_string(i) + (name.empty() ? "" : " '" + name + "'");
}

bool parse_index(const std::string& s, std::size_t& out) {
  if (s.empty() || s.size() > 9 ||
      !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  out = std::stoul(s);
  return true;
}

int path_index(const std::string& path) {
  for (int i = 0; i < 3; ++i)
    if (path == kPaths[i]) return i;
  return -1;
}

std::optional<anim::Interpolation> interpolation(const std::string& s) {
  if (s == "LINEAR") return anim::Interpolation::Linear;
  if (s == "STEP") return anim::Interpolation::Step;
  if (s == "CUBICSPLINE") return anim::Interpolation::CubicSpline;
  return std::nullopt;
}

// "0 'Walk', 1 'Run'": at most 20 entries, for messages.
template <typename Name>
std::string listing(std::size_t n, const Name& name_of) {
  std::string out;
  for (std::size_t i = 0; i < n && i < 20; ++i)
    out += (i ? ", " : "") + std::to_string(i) + (name_of(i).empty() ? "" : " '" + name_of(i) + "'");
  if (n > 20) out += ", ...";
  return out;
}

class Importer {
 public:
  Importer(const tinygltf::Model& m, const std::vector<RawAnimation>& anims, const std::string& file)
      : m_(m), anims_(anims), file_(file), acc_(m) {}

  ImportedAnimation run(const AnimationSelection& sel);
  // For the hierarchy importer (gltf_anim_data.h's node_clip and pick_animation).
  void set_animation(std::size_t a) { ai_ = a; }
  anim::Clip node_clip(std::size_t node) const;
  std::size_t pick(const std::string& sel) const { return pick_animation(sel); }
  void check(std::vector<std::string>& warnings) const { check_channels(warnings); }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw LoadError(file_ + ": " + what); }
  std::string anim_label() const { return named("animation", ai_, anims_[ai_].name); }
  std::string node_label(std::size_t n) const { return named("node", n, m_.nodes[n].name); }
  std::string channel_label(std::size_t c) const {
    const RawChannel& ch = anims_[ai_].channels[c];
    std::string s = anim_label() + ": channel " + std::to_string(c);
    if (ch.node >= 0 && std::size_t(ch.node) < m_.nodes.size())
      s += " (" + (ch.path.empty() ? std::string("no path") : ch.path) + " of " +
           node_label(std::size_t(ch.node)) + ")";
    return s;
  }

  std::size_t pick_animation(const std::string& sel) const;
  void check_channels(std::vector<std::string>& warnings) const;
  std::size_t pick_node(const std::string& sel) const;
  std::array<int, 3> node_channels(std::size_t node) const;
  template <typename T>
  anim::Track<T> read_track(std::size_t channel, int path) const;
  anim::Tracks read_tracks(std::size_t node, const std::array<int, 3>& channels) const;

  const tinygltf::Model& m_;
  const std::vector<RawAnimation>& anims_;
  const std::string& file_;
  gltf_anim::Accessors acc_;
  std::size_t ai_ = 0;
};

std::size_t Importer::pick_animation(const std::string& sel) const {
  if (anims_.empty())
    fail("has no animations (expected at least one, with translation, rotation or scale channels)");
  const auto names = [&](std::size_t i) { return anims_[i].name; };
  std::size_t i = 0;
  if (sel.empty()) return 0;
  if (parse_index(sel, i)) {
    if (i < anims_.size()) return i;
    fail("animation index " + sel + " does not exist (animations: " + listing(anims_.size(), names) + ")");
  }
  for (i = 0; i < anims_.size(); ++i)
    if (anims_[i].name == sel) return i;
  fail("has no animation named '" + sel + "' (animations: " + listing(anims_.size(), names) + ")");
}

// Every channel of the selected animation: sampler and node exist; animation pointers are refused (what
// they animate could be the node we play).
void Importer::check_channels(std::vector<std::string>& warnings) const {
  const RawAnimation& a = anims_[ai_];
  for (std::size_t c = 0; c < a.channels.size(); ++c) {
    const RawChannel& ch = a.channels[c];
    if (ch.pointer)
      fail(channel_label(c) +
           ": KHR_animation_pointer channels are not supported (only a node's translation, rotation and "
           "scale)");
    if (std::size_t(ch.sampler) >= a.samplers.size())
      fail(channel_label(c) + ": sampler " + std::to_string(ch.sampler) +
           " does not exist (the animation has " + std::to_string(a.samplers.size()) + ")");
    if (ch.node >= 0 && std::size_t(ch.node) >= m_.nodes.size())
      fail(channel_label(c) + ": node " + std::to_string(ch.node) + " does not exist (the file has " +
           std::to_string(m_.nodes.size()) + " nodes)");
    if (ch.node < 0) warnings.push_back(file_ + ": " + channel_label(c) + ": targets no node; ignored");
  }
}

std::size_t Importer::pick_node(const std::string& sel) const {
  const RawAnimation& a = anims_[ai_];
  std::size_t n = 0;
  if (sel.empty()) {
    for (const RawChannel& ch : a.channels)
      if (ch.node >= 0 && path_index(ch.path) >= 0) return std::size_t(ch.node);
    const bool weights = std::any_of(a.channels.begin(), a.channels.end(),
                                     [](const RawChannel& c) { return c.path == "weights"; });
    fail(anim_label() + ": animates no node's translation, rotation or scale" +
         (weights ? " (it has morph target weights channels, which are not supported)" : ""));
  }
  const auto names = [&](std::size_t i) { return m_.nodes[i].name; };
  if (!parse_index(sel, n)) {
    for (n = 0; n < m_.nodes.size() && m_.nodes[n].name != sel; ++n) {
    }
    if (n == m_.nodes.size())
      fail("has no node named '" + sel + "' (nodes: " + listing(m_.nodes.size(), names) + ")");
  } else if (n >= m_.nodes.size()) {
    fail("node index " + sel + " does not exist (nodes: " + listing(m_.nodes.size(), names) + ")");
  }
  std::string animated;
  std::vector<int> seen;
  for (const RawChannel& ch : a.channels) {
    if (ch.node == int(n)) return n;
    if (ch.node < 0 || std::find(seen.begin(), seen.end(), ch.node) != seen.end()) continue;
    seen.push_back(ch.node);
    animated += (animated.empty() ? "" : ", ") + node_label(std::size_t(ch.node));
  }
  fail(anim_label() + " does not animate " + node_label(n) + " (it animates " +
       (animated.empty() ? "no node" : animated) + ")");
}

// The node's channel per path (−1: none), refusing morph weights, unknown paths and duplicates.
std::array<int, 3> Importer::node_channels(std::size_t node) const {
  std::array<int, 3> out{-1, -1, -1};
  const RawAnimation& a = anims_[ai_];
  for (std::size_t c = 0; c < a.channels.size(); ++c) {
    const RawChannel& ch = a.channels[c];
    if (ch.node != int(node)) continue;
    if (ch.path == "weights")
      fail(channel_label(c) +
           ": morph target weights are not supported (only translation, rotation and scale)");
    const int p = path_index(ch.path);
    if (p < 0)
      fail(channel_label(c) + ": unknown target path '" + ch.path +
           "' (expected translation, rotation or scale)");
    if (out[std::size_t(p)] >= 0)
      fail(channel_label(c) + ": channel " + std::to_string(out[std::size_t(p)]) + " already animates the " +
           ch.path + " of this node; a node takes one channel per path");
    out[std::size_t(p)] = int(c);
  }
  return out;
}

bool finite_value(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite_value(math::Quat q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

// What makes a key value unusable, in words ("" when it is fine). path: 0 translation, 1 rotation, 2 scale.
std::string value_problem(glm::vec3 v, int path) {
  if (!finite_value(v)) return "is not finite";
  for (int c = 0; c < 3; ++c) {
    if (std::fabs(v[c]) > anim::kMaxMagnitude)
      return "has a component beyond ±" + shortest(anim::kMaxMagnitude);
    if (path == 2 && !(v[c] > 0.0f))
      return "has a component <= 0 (zero and negative scales are not supported)";
  }
  return "";
}
std::string value_problem(math::Quat q, int) {
  if (!finite_value(q)) return "is not finite";
  if (q.x == 0.0f && q.y == 0.0f && q.z == 0.0f && q.w == 0.0f)
    return "is the zero quaternion (expected a rotation)";
  return "";
}

template <typename T>
anim::Track<T> Importer::read_track(std::size_t c, int path) const {
  const RawChannel& ch = anims_[ai_].channels[c];
  const gltf_anim::RawSampler& s = anims_[ai_].samplers[std::size_t(ch.sampler)];
  const std::string where = channel_label(c) + ": sampler " + std::to_string(ch.sampler);
  const std::optional<anim::Interpolation> mode = interpolation(s.interpolation);
  if (!mode)
    fail(where + ": unknown interpolation '" + s.interpolation + "' (expected LINEAR, STEP or CUBICSPLINE)");
  const bool cubic = *mode == anim::Interpolation::CubicSpline;
  anim::Track<T> tr;
  tr.times = acc_.times(s.input, file_ + ": " + where + " input");
  std::vector<T> out;
  if constexpr (std::is_same_v<T, math::Quat>)
    out = acc_.quats(s.output, file_ + ": " + where + " output");
  else
    out = acc_.vec3s(s.output, file_ + ": " + where + " output");
  const std::size_t n = tr.times.size(), expected = cubic ? 3 * n : n;
  if (out.size() != expected)
    fail(where + ": output accessor " + std::to_string(s.output) + " has " + std::to_string(out.size()) +
         " elements, expected " + std::to_string(expected) +
         (cubic ? " (3 per input time for CUBICSPLINE: in-tangent, value, out-tangent)"
                : " (one per input time)"));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const bool is_value = !cubic || i % 3 == 1;
    const std::string problem =
        is_value ? value_problem(out[i], path) : (finite_value(out[i]) ? "" : "is not finite");
    if (problem.empty()) continue;
    std::string what = where;
    what.append(": output ")
        .append(std::to_string(i))
        .append(is_value ? " " : " (a tangent) ")
        .append(problem);
    fail(what);
  }
  tr.interpolation.assign(n, *mode);
  if (!cubic) {
    tr.values = std::move(out);
    return tr;
  }
  for (std::size_t i = 0; i < n; ++i) {
    tr.in_tangents.push_back(out[3 * i]);
    tr.values.push_back(out[3 * i + 1]);
    tr.out_tangents.push_back(out[3 * i + 2]);
  }
  return tr;
}

// A path without a channel keeps the node's own value: on the channels' shared times when they all
// have the same times and a non-cubic interpolation (so the clip keeps a keyframe view), else one key.
template <typename T>
void constant_track(anim::Track<T>& out, const T& value, const anim::Tracks& t,
                    const std::array<int, 3>& ch) {
  const anim::Vec3Track* ref_t = ch[0] >= 0 ? &t.translation : nullptr;
  const anim::Vec3Track* ref_s = ch[2] >= 0 ? &t.scale : nullptr;
  const anim::QuatTrack* ref_r = ch[1] >= 0 ? &t.rotation : nullptr;
  const std::vector<float>* times = ref_t ? &ref_t->times : ref_r ? &ref_r->times : &ref_s->times;
  const std::vector<anim::Interpolation>* modes = ref_t   ? &ref_t->interpolation
                                                  : ref_r ? &ref_r->interpolation
                                                          : &ref_s->interpolation;
  bool shared = modes->front() != anim::Interpolation::CubicSpline;
  if (ref_t) shared = shared && ref_t->times == *times && ref_t->interpolation == *modes;
  if (ref_r) shared = shared && ref_r->times == *times && ref_r->interpolation == *modes;
  if (ref_s) shared = shared && ref_s->times == *times && ref_s->interpolation == *modes;
  float start = times->front();
  for (const auto* tt : {&t.translation.times, &t.rotation.times, &t.scale.times})
    if (!tt->empty()) start = std::min(start, tt->front());
  out.times = shared ? *times : std::vector<float>{start};
  out.interpolation = shared ? *modes : std::vector<anim::Interpolation>{anim::Interpolation::Linear};
  out.values.assign(out.times.size(), value);
}

anim::Tracks Importer::read_tracks(std::size_t node, const std::array<int, 3>& ch) const {
  const tinygltf::Node& n = m_.nodes[node];
  if (!n.matrix.empty())
    fail(node_label(node) +
         " has a matrix; an animated node must give translation, rotation and scale instead "
         "(glTF 2.0: a node targeted by an animation has no matrix)");
  anim::Tracks t;
  if (ch[0] >= 0) t.translation = read_track<glm::vec3>(std::size_t(ch[0]), 0);
  if (ch[1] >= 0) t.rotation = read_track<math::Quat>(std::size_t(ch[1]), 1);
  if (ch[2] >= 0) t.scale = read_track<glm::vec3>(std::size_t(ch[2]), 2);
  // The node's own values; one beyond the float range becomes NaN, which Clip::from_tracks refuses
  // (converting it to float directly would be undefined).
  const auto d = [](const std::vector<double>& v, std::size_t i, double def) {
    const double x = v.size() > i ? v[i] : def;
    return std::fabs(x) <= FLT_MAX ? float(x) : std::numeric_limits<float>::quiet_NaN();
  };
  if (ch[0] < 0)
    constant_track(t.translation,
                   glm::vec3(d(n.translation, 0, 0), d(n.translation, 1, 0), d(n.translation, 2, 0)), t, ch);
  if (ch[1] < 0)
    constant_track(
        t.rotation,
        math::Quat{d(n.rotation, 0, 0), d(n.rotation, 1, 0), d(n.rotation, 2, 0), d(n.rotation, 3, 1)}, t,
        ch);
  if (ch[2] < 0)
    constant_track(t.scale, glm::vec3(d(n.scale, 0, 1), d(n.scale, 1, 1), d(n.scale, 2, 1)), t, ch);
  return t;
}

// The node's channels of the current animation as a clip in the book's axes (see run()).
anim::Clip Importer::node_clip(std::size_t node) const {
  const std::array<int, 3> ch = node_channels(node);
  anim::Tracks tracks = anim::switch_handedness(read_tracks(node, ch));
  try {
    return anim::Clip::from_tracks(std::move(tracks), true);
  } catch (const anim::ClipError& e) {
    fail(anim_label() + ": " + node_label(node) + " (in the book's axes): " + e.what());
  }
}

}  // namespace

std::size_t gltf_anim::pick_animation(const tinygltf::Model& m, const std::vector<RawAnimation>& anims,
                                      const std::string& file, const std::string& selection) {
  return Importer(m, anims, file).pick(selection);
}

void gltf_anim::check_animation(const tinygltf::Model& m, const std::vector<RawAnimation>& anims,
                                const std::string& file, std::size_t animation,
                                std::vector<std::string>& warnings) {
  Importer imp(m, anims, file);
  imp.set_animation(animation);
  imp.check(warnings);
}

anim::Clip gltf_anim::node_clip(const tinygltf::Model& m, const std::vector<RawAnimation>& anims,
                                const std::string& file, std::size_t animation, std::size_t node) {
  Importer imp(m, anims, file);
  imp.set_animation(animation);
  return imp.node_clip(node);
}

ImportedAnimation Importer::run(const AnimationSelection& sel) {
  ImportedAnimation out;
  ai_ = pick_animation(sel.animation);
  check_channels(out.warnings);
  const std::size_t node = pick_node(sel.node);
  const std::array<int, 3> ch = node_channels(node);
  anim::Tracks tracks = anim::switch_handedness(read_tracks(node, ch));
  try {
    out.clip = anim::Clip::from_tracks(std::move(tracks), true);
  } catch (const anim::ClipError& e) {
    fail(anim_label() + ": " + node_label(node) + " (in the book's axes): " + e.what());
  }
  out.animation_index = ai_;
  out.animation_name = anims_[ai_].name;
  out.node_index = node;
  out.node_name = m_.nodes[node].name;
  out.channels = std::size_t(std::count_if(ch.begin(), ch.end(), [](int c) { return c >= 0; }));
  gltf_anim::apply_extras(anims_[ai_].extras, out, file_ + ": " + anim_label());
  return out;
}

ImportedAnimation parse_gltf_animation(std::string_view bytes, const std::string& name,
                                       const std::filesystem::path& base_dir,
                                       const AnimationSelection& selection) {
  const tinygltf::Model model = read_gltf_model(bytes, name, base_dir);
  const std::vector<RawAnimation> anims = gltf_anim::read_animations(bytes, name);
  Importer imp(model, anims, name);
  return imp.run(selection);
}

ImportedAnimation load_gltf_animation(const std::filesystem::path& path,
                                      const AnimationSelection& selection) {
  const std::string name = path.string();
  const std::string bytes = read_gltf_file(path, name);
  return parse_gltf_animation(bytes, name, path.parent_path(), selection);
}

GltfAnimationSummary summarize_gltf_animations(const std::filesystem::path& path) {
  const std::string name = path.string();
  const std::string bytes = read_gltf_file(path, name);
  const tinygltf::Model model = read_gltf_model(bytes, name, path.parent_path());
  const gltf_anim::Accessors acc(model);
  GltfAnimationSummary s;
  for (const tinygltf::Node& n : model.nodes) s.nodes.push_back(n.name);
  for (const RawAnimation& a : gltf_anim::read_animations(bytes, name)) {
    GltfAnimationSummary::Animation out{a.name, {}};
    for (const RawChannel& c : a.channels) {
      const bool has = std::size_t(c.sampler) < a.samplers.size();
      out.channels.push_back({c.node, c.pointer ? std::string("pointer") : c.path,
                              has ? a.samplers[std::size_t(c.sampler)].interpolation : std::string("?"),
                              has ? acc.count(a.samplers[std::size_t(c.sampler)].input) : 0});
    }
    s.animations.push_back(std::move(out));
  }
  return s;
}

}  // namespace qs::assets
