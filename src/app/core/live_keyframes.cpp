#include "app/core/live_keyframes.h"

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <utility>

#include <glm/trigonometric.hpp>

#include "app/core/keyframes_source.h"
#include "base/atomic_file.h"
#include "io/keyframes_json.h"
#include "math/quat.h"

namespace qs::app {

namespace {
// The text whose author's forms the table shows: a JSON file's own (read_keyframes_text), for a glTF
// file the keyframes JSON a quatskull export keeps in its extras (authored_json: only when it gives
// exactly the clip). None for a glTF file without it: rows then come from the clip.
const std::string* author_forms(bool gltf, const std::string& text) {
  return gltf && text.empty() ? nullptr : &text;
}
}  // namespace

KeyRow to_row(const anim::Keyframe& k) {
  const math::AxisAngle aa = math::to_axis_angle(k.rotation);
  return {.time = k.time,
          .translation = k.translation,
          .scale = k.scale,
          .axis = aa.axis,
          .degrees = glm::degrees(aa.radians),
          .interpolation = k.interpolation};
}

namespace {
// `v` rounded to `decimals` places (in double, so 0.48 becomes the float nearest 0.48).
float rounded(float v, int decimals) {
  const double f = std::pow(10.0, decimals);
  const double r = std::round(double(v) * f) / f;
  return r == 0.0 ? 0.0f : float(r);  // never -0
}
glm::vec3 rounded(glm::vec3 v, int decimals) {
  return {rounded(v.x, decimals), rounded(v.y, decimals), rounded(v.z, decimals)};
}
// A new key's row as a person would write it (see add_after); its time stays strictly between `prev`
// and `next` (more decimals when 1 ms is too coarse for them).
KeyRow tidy(KeyRow r, float prev, float next) {
  int d = 3;
  while (d < 9 && !(rounded(r.time, d) > prev && rounded(r.time, d) < next)) ++d;
  r.time = d < 9 ? rounded(r.time, d) : r.time;
  r.translation = rounded(r.translation, 4);
  const glm::vec3 s = rounded(r.scale, 4);
  if (s.x != 0.0f && s.y != 0.0f && s.z != 0.0f) r.scale = s;
  const glm::vec3 axis = rounded(r.axis, 4);
  if (axis != glm::vec3(0.0f)) r.axis = axis;
  r.degrees = rounded(r.degrees, 2);
  return r;
}
}  // namespace

LiveKeyframes::LiveKeyframes(std::filesystem::path path, std::FILE* log, assets::AnimationSelection selection)
    : path_(std::move(path)), log_(log), selection_(std::move(selection)) {
  io::LoadResult r = load_any_keyframes(path_, selection_);
  std::string all;
  for (const io::Diagnostic& d : r.diagnostics) {
    if (d.warning && log_) std::fprintf(log_, "keyframes: %s\n", d.to_string().c_str());
    if (!d.warning) all += (all.empty() ? "" : "\n") + d.to_string();
  }
  if (!r.clip) throw std::runtime_error(all.empty() ? path_.string() + ": cannot load keyframes" : all);
  const bool gltf = is_gltf_path(path_);
  const std::string text = gltf ? authored_json(path_, *r.clip, selection_) : read_keyframes_text(path_);
  adopt(std::move(*r.clip), author_forms(gltf, text));
  history_ = UndoHistory<Snapshot>(snapshot());
  mark_clean();
  if (log_) std::fprintf(log_, "keyframes: loaded %s (%zu keys)\n", path_.c_str(), clip().size());
}

LiveKeyframes::LiveKeyframes(std::filesystem::path path, anim::Clip initial, std::FILE* log,
                             assets::AnimationSelection selection)
    : path_(std::move(path)), log_(log), selection_(std::move(selection)) {
  const bool gltf = is_gltf_path(path_);
  const std::string text = gltf ? authored_json(path_, initial, selection_) : read_keyframes_text(path_);
  adopt(std::move(initial), author_forms(gltf, text));
  history_ = UndoHistory<Snapshot>(snapshot());
  mark_clean();
}

void LiveKeyframes::adopt(anim::Clip c, const std::string* text) {
  player_.replace(std::move(c));
  keys_.assign(clip().keys().begin(), clip().keys().end());
  std::optional<io::AuthoredFile> a = text ? io::read_authored(*text) : std::nullopt;
  if (a && a->keys.size() != keys_.size()) a.reset();  // the file changed since
  authored_ = a ? std::make_shared<const io::AuthoredFile>(std::move(*a)) : nullptr;
  rows_.clear();
  origin_.clear();
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    rows_.push_back(authored_ ? authored_->keys[i].fields : to_row(keys_[i]));
    origin_.push_back(authored_ ? static_cast<int>(i) : -1);
  }
  loop_ = clip().loop();
  invalid_.clear();
  error_.clear();
  ++generation_;
}

LiveKeyframes::Snapshot LiveKeyframes::snapshot() const {
  return {authored_, origin_, keys_, rows_, loop_, invalid_, std::make_shared<const anim::Clip>(clip())};
}

void LiveKeyframes::record(std::uint64_t gesture) {
  if (gesture != 0 && gesture == gesture_)
    history_.replace(snapshot());
  else
    history_.record(snapshot());
  gesture_ = gesture;
}

void LiveKeyframes::restore(const Snapshot& s) {
  authored_ = s.authored;
  origin_ = s.origin;
  keys_ = s.keys;
  rows_ = s.rows;
  loop_ = s.loop;
  invalid_ = s.invalid;
  error_ = invalid_.empty() ? "" : "edit: " + invalid_ + " (keeping the last good animation)";
  player_.replace(*s.clip);
  gesture_ = 0;
  ++generation_;
}

void LiveKeyframes::mark_clean() {
  history_.mark_clean();
  clean_ = history_.current();
}

namespace {
bool same_row(const KeyRow& a, const KeyRow& b) {
  return a.time == b.time && a.translation == b.translation && a.scale == b.scale && a.axis == b.axis &&
         a.degrees == b.degrees && a.interpolation == b.interpolation;
}
}  // namespace

bool LiveKeyframes::dirty() const {
  // What save() would write is a function of these: the author's text (the same object: it is replaced
  // only by a load, reload or save), which of its keys each row is, the rows and the loop flag.
  if (authored_ != clean_.authored || origin_ != clean_.origin || loop_ != clean_.loop ||
      rows_.size() != clean_.rows.size())
    return true;
  for (std::size_t i = 0; i < rows_.size(); ++i)
    if (!same_row(rows_[i], clean_.rows[i])) return true;
  return false;
}

bool LiveKeyframes::undo() {
  const Snapshot* s = history_.undo();
  if (s) restore(*s);
  return s != nullptr;
}

bool LiveKeyframes::cancel_gesture(std::uint64_t gesture) {
  if (gesture == 0 || gesture != gesture_) return false;
  const Snapshot* s = history_.drop();
  if (s) restore(*s);
  return s != nullptr;
}

bool LiveKeyframes::redo() {
  const Snapshot* s = history_.redo();
  if (s) restore(*s);
  return s != nullptr;
}

bool LiveKeyframes::reload() {
  const bool gltf = is_gltf_path(path_);
  std::string text =
      gltf ? std::string() : read_keyframes_text(path_);  // read first: the text that gets parsed
  io::LoadResult r = load_any_keyframes(path_, selection_);
  if (r.clip) {
    for (const io::Diagnostic& d : r.diagnostics)
      if (log_) std::fprintf(log_, "keyframes: %s\n", d.to_string().c_str());
    if (gltf) text = authored_json(path_, *r.clip, selection_);
    adopt(std::move(*r.clip), author_forms(gltf, text));
    record(0);  // undo brings back what the reload replaced
    mark_clean();
    ++reloads_;
    if (log_) std::fprintf(log_, "keyframes: reloaded %s (%zu keys)\n", path_.c_str(), clip().size());
    return true;
  }
  ++rejected_;
  error_.clear();
  rejection_.clear();
  for (const io::Diagnostic& d : r.diagnostics) {
    if (d.warning) continue;
    rejection_.push_back(d);
    if (error_.empty()) error_ = d.to_string();
    if (log_) std::fprintf(log_, "keyframes: %s (keeping the last good animation)\n", d.to_string().c_str());
  }
  if (rejection_.empty()) {  // the loader always says why; this only keeps rejection() non-empty
    io::Diagnostic d;
    d.file = path_.string();
    d.message = "invalid keyframes file";
    error_ = d.to_string();
    rejection_.push_back(std::move(d));
  }
  return false;
}

bool LiveKeyframes::open(std::filesystem::path path) {
  io::LoadResult r = load_any_keyframes(path);
  if (!r.clip) {
    error_ = path.string() + ": cannot load keyframes";
    for (const io::Diagnostic& d : r.diagnostics)
      if (!d.warning) {
        error_ = d.to_string();
        break;
      }
    return false;
  }
  path_ = std::move(path);
  save_path_.clear();
  selection_ = {};
  const bool gltf = is_gltf_path(path_);
  const std::string text = gltf ? authored_json(path_, *r.clip) : read_keyframes_text(path_);
  adopt(std::move(*r.clip), author_forms(gltf, text));
  history_ = UndoHistory<Snapshot>(snapshot());  // a new file: undo never steps back into the last one
  mark_clean();
  if (log_) std::fprintf(log_, "keyframes: opened %s (%zu keys)\n", path_.c_str(), clip().size());
  return true;
}

bool LiveKeyframes::rebuild(std::uint64_t gesture) {
  bool ok = true;
  try {
    player_.replace(anim::Clip::build(keys_, loop_));
    invalid_.clear();
    error_.clear();
    ++generation_;
  } catch (const std::exception& e) {
    invalid_ = e.what();
    error_ = "edit: " + invalid_ + " (keeping the last good animation)";
    ok = false;
  }
  record(gesture);
  return ok;
}

bool LiveKeyframes::editable() {
  if (!clip().keys().empty() || clip().empty()) return true;
  error_ =
      "edit: this animation's tracks have their own key times or cubic-spline segments; it plays, but "
      "cannot be edited as keyframes";
  return false;
}

bool LiveKeyframes::edit(std::size_t i, const KeyRow& row, std::uint64_t gesture) {
  if (i >= rows_.size() || !editable()) return false;
  KeyRow& old = rows_[i];
  anim::Keyframe& k = keys_[i];
  if (row.time != old.time) k.time = row.time;
  if (row.translation != old.translation) k.translation = row.translation;
  if (row.scale != old.scale) k.scale = row.scale;
  if (row.interpolation != old.interpolation) k.interpolation = row.interpolation;
  if (row.axis != old.axis || row.degrees != old.degrees) {
    try {
      k.rotation = math::from_axis_angle(row.axis, glm::radians(row.degrees));
    } catch (const std::exception&) {
      old = row;
      invalid_ = "keyframes[" + std::to_string(i) + "].rotation: the axis must be a non-zero vector";
      error_ = "edit: " + invalid_;
      record(gesture);
      return false;
    }
  }
  old = row;
  return rebuild(gesture);
}

bool LiveKeyframes::add_after(std::size_t i) {
  if (!editable()) return false;
  anim::Keyframe k;
  std::size_t at = 0;
  if (!keys_.empty()) {
    if (i >= keys_.size()) i = keys_.size() - 1;
    at = i + 1;
    if (at < keys_.size()) {
      k.time = 0.5f * (keys_[i].time + keys_[at].time);
      const anim::Pose p = clip().sample(k.time);
      k.translation = p.translation;
      k.scale = p.scale;
      k.rotation = p.rotation;
    } else {
      k = keys_[i];
      k.time = keys_[i].time + 1.0f;
    }
  }
  const float prev = at > 0 ? keys_[at - 1].time : -INFINITY;
  const float next = at < keys_.size() ? keys_[at].time : INFINITY;
  const KeyRow row = tidy(to_row(k), prev, next);
  k.time = row.time;
  k.translation = row.translation;
  k.scale = row.scale;
  k.rotation = math::from_axis_angle(row.axis, glm::radians(row.degrees));
  keys_.insert(keys_.begin() + static_cast<std::ptrdiff_t>(at), k);
  rows_.insert(rows_.begin() + static_cast<std::ptrdiff_t>(at), row);
  origin_.insert(origin_.begin() + static_cast<std::ptrdiff_t>(at), -1);
  return rebuild();
}

bool LiveKeyframes::remove(std::size_t i) {
  if (i >= keys_.size() || !editable()) return false;
  keys_.erase(keys_.begin() + static_cast<std::ptrdiff_t>(i));
  rows_.erase(rows_.begin() + static_cast<std::ptrdiff_t>(i));
  origin_.erase(origin_.begin() + static_cast<std::ptrdiff_t>(i));
  return rebuild();
}

void LiveKeyframes::set_loop(bool loop) {
  if (loop == loop_ || !editable()) return;
  loop_ = loop;
  rebuild();
}

bool LiveKeyframes::save() {
  if (is_gltf_path(save_path())) {
    error_ = "save: " + save_path().string() +
             " is a glTF file; edits are not written into it (save them as keyframes "
             "JSON, and `quatskull export` makes a GLB from that)";
    return false;
  }
  if (!invalid_.empty()) {
    error_ = "save: " + invalid_ + " (nothing written)";
    if (log_) std::fprintf(log_, "keyframes: %s\n", error_.c_str());
    return false;
  }
  const std::filesystem::path target = save_path();
  // The author's form when the file's was read; machine form (to_json) otherwise, or should the
  // splice ever not read back as the clip being played.
  std::string text = authored_ ? io::write_authored(*authored_, rows_, origin_, loop_) : io::to_json(clip());
  io::LoadResult back = io::parse_keyframes(text, target.string());
  if (!back.clip || back.clip->size() != clip().size()) {
    if (log_ && authored_)
      std::fprintf(log_,
                   "keyframes: note: the edits could not be written in the file's own form (%s); writing "
                   "machine form\n",
                   back.diagnostics.empty() ? "keys lost" : back.diagnostics[0].to_string().c_str());
    text = io::to_json(clip());
    back = io::parse_keyframes(text, target.string());
  }
  try {
    if (!back.clip) throw std::runtime_error(target.string() + ": the keys do not form a valid file");
    if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
    base::write_file_atomically(target, text);
  } catch (const std::exception& e) {
    error_ = std::string("save: ") + e.what();
    if (log_) std::fprintf(log_, "keyframes: %s\n", error_.c_str());
    return false;
  }
  path_ = target;
  save_path_.clear();
  adopt(std::move(*back.clip), &text);  // play exactly what the file now says
  history_.replace(snapshot());         // the same step, now as the file holds it
  mark_clean();
  gesture_ = 0;
  if (log_) std::fprintf(log_, "keyframes: saved %s (%zu keys)\n", path_.c_str(), clip().size());
  return true;
}

}  // namespace qs::app
