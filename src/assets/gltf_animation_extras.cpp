// The quatskull extras of an exported animation: written by the exporter, read back by the importer so
// that JSON → GLB → import gives the same clip (see gltf_anim_data.h).
#include <algorithm>
#include <cfloat>
#include <cmath>

#include "assets/gltf_anim_data.h"
#include "assets/gltf_animation.h"

namespace qs::assets::gltf_anim {
namespace {

using nlohmann::json;

struct ExtraKey {
  float time;
  anim::Interpolation mode;
};

// The channel times a keyframe list explains: every key time, for a STEP key the float just below the
// next key's time (where the exporter puts the held value again), and in the rotation channel any time
// inside a cubic key's segment (the exporter's samples of its SQUAD).
bool explained(float t, const std::vector<ExtraKey>& keys, bool rotation) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (t == keys[i].time) return true;
    if (i + 1 < keys.size() && keys[i].mode == anim::Interpolation::Step &&
        t == std::nextafter(keys[i + 1].time, -INFINITY))
      return true;
    if (rotation && i + 1 < keys.size() && keys[i].mode == anim::Interpolation::Cubic && t > keys[i].time &&
        t < keys[i + 1].time)
      return true;
  }
  return false;
}

// The clip from the extras' keys with the channels' values at those times, or why it does not fit.
std::optional<anim::Clip> keyframe_clip(const anim::Clip& channels, const std::vector<ExtraKey>& keys,
                                        bool loop, std::string& why) {
  const anim::Tracks& t = channels.tracks();
  const std::vector<float>* lists[3] = {&t.translation.times, &t.rotation.times, &t.scale.times};
  for (int p = 0; p < 3; ++p) {
    for (const ExtraKey& k : keys)
      if (!std::binary_search(lists[p]->begin(), lists[p]->end(), k.time)) {
        why = "key time " + std::to_string(k.time) + " is not a key of the " +
              anim::path_name(anim::Path(p)) + " channel";
        return std::nullopt;
      }
    for (float x : *lists[p])
      if (!explained(x, keys, anim::Path(p) == anim::Path::Rotation)) {
        why = "the " + std::string(anim::path_name(anim::Path(p))) + " channel has a key at " +
              std::to_string(x) + " that the keyframes do not have";
        return std::nullopt;
      }
  }
  std::vector<anim::Keyframe> out;
  for (const ExtraKey& k : keys) {
    const anim::Pose p = channels.sample(k.time);  // exact: k.time is a key of every channel
    out.push_back({k.time, p.translation, p.scale, p.rotation, k.mode});
  }
  try {
    return anim::Clip::build(std::move(out), loop);
  } catch (const anim::ClipError& e) {
    why = e.what();
    return std::nullopt;
  }
}

// The extras' keyframe list, or why it cannot be read.
std::optional<std::vector<ExtraKey>> read_keys(const json& list, std::string& why) {
  if (!list.is_array() || list.empty()) {
    why = "'keyframes' is not a non-empty array";
    return std::nullopt;
  }
  std::vector<ExtraKey> keys;
  for (const json& k : list) {
    const auto t = k.is_object() ? k.find("time") : k.end();
    const auto m = k.is_object() ? k.find("interpolation") : k.end();
    const std::optional<anim::Interpolation> mode =
        m != k.end() && m->is_string() ? anim::interpolation_from_word(m->get<std::string>()) : std::nullopt;
    if (t == k.end() || !t->is_number() || !mode) {
      why = "a key is not {\"time\": number, \"interpolation\": \"linear\", \"step\" or \"cubic\"}";
      return std::nullopt;
    }
    const double time = t->get<double>();  // a double beyond the float range would not convert
    if (!(std::fabs(time) <= FLT_MAX)) {
      why = "a key time is beyond the float range";
      return std::nullopt;
    }
    keys.push_back({float(time), *mode});
  }
  return keys;
}

}  // namespace

json make_extras(const anim::Clip& clip, std::string_view keyframes_json) {
  json q = {{"version", 1}, {"loop", clip.loop()}};
  if (!clip.keys().empty()) {
    json keys = json::array();
    for (const anim::Keyframe& k : clip.keys())
      keys.push_back({{"time", double(k.time)},
                      {"interpolation", std::string(anim::interpolation_word(k.interpolation))}});
    q["keyframes"] = std::move(keys);
    if (!keyframes_json.empty()) q["keyframes_json"] = std::string(keyframes_json);
  }
  return {{"quatskull", std::move(q)}};
}

void apply_extras(const json& extras, ImportedAnimation& out, const std::string& label) {
  if (!extras.is_object() || !extras.contains("quatskull")) return;
  const json& q = extras["quatskull"];
  const auto ignored = [&](const std::string& why) {
    out.warnings.push_back(label + ": extras.quatskull ignored (" + why +
                           "); the channels are used as they are");
  };
  if (!q.is_object() || !q.contains("version") || q["version"] != 1) return ignored("not version 1");
  bool loop = true;
  if (q.contains("loop")) {
    if (!q["loop"].is_boolean()) return ignored("'loop' is not true or false");
    loop = q["loop"].get<bool>();
  }
  std::optional<anim::Clip> clip;
  if (q.contains("keyframes")) {
    std::string why;
    const std::optional<std::vector<ExtraKey>> keys = read_keys(q["keyframes"], why);
    if (keys) clip = keyframe_clip(out.clip, *keys, loop, why);
    if (!clip) return ignored(why);
    out.from_extras = true;
    if (q.contains("keyframes_json")) {
      if (q["keyframes_json"].is_string())
        out.keyframes_json = q["keyframes_json"].get<std::string>();
      else
        out.warnings.push_back(label + ": extras.quatskull.keyframes_json ignored (not a string)");
    }
  } else {
    clip = anim::Clip::from_tracks(out.clip.tracks(), loop);
  }
  out.clip = std::move(*clip);
}

}  // namespace qs::assets::gltf_anim
