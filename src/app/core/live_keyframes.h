// The window's animation data: the keyframes file it plays (reloaded when it changes on disk, the last
// good animation kept when a new version is invalid), the overlay's editable copy of the keys and their
// undo history (every change of the table is a step, an accepted reload too).
// No ImGui, no Vulkan: the overlay only calls these, so the logic is unit-tested on its own.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "anim/clip.h"
#include "app/core/clip_player.h"
#include "app/core/undo_history.h"
#include "assets/gltf_animation.h"
#include "io/diagnostic.h"
#include "io/keyframes_authored.h"

namespace qs::app {

// One table row as the user edits it: the key as the author wrote it (axis and degrees as given, with
// their sign; rotation as axis + degrees). Rows are kept next to the keys so that editing the degrees of
// a 0° rotation keeps the axis the user typed.
using KeyRow = io::KeyFields;

class LiveKeyframes {
 public:
  // Loads `path`; throws std::runtime_error with every diagnostic when the first load fails (there is
  // no last good animation to fall back to yet). `log` receives the "keyframes: ..." lines.
  // A .gltf/.glb `path` plays the animation and node `selection` picks (see keyframes_source.h).
  explicit LiveKeyframes(std::filesystem::path path, std::FILE* log = stderr,
                         assets::AnimationSelection selection = {});
  // Starts from a clip the caller already loaded from `path` (load_scene_assets), so the file is not
  // read and its warnings are not printed twice; later changes are picked up by reload().
  LiveKeyframes(std::filesystem::path path, anim::Clip initial, std::FILE* log = stderr,
                assets::AnimationSelection selection = {});

  // Reads the file again. Valid: it becomes the animation (and the table, as one undo step: Ctrl+Z
  // brings back edits a reload replaced), logs "keyframes: reloaded FILE (N keys)", returns true. Invalid:
  // the current animation stays, each error is logged as "keyframes: FILE:L:C: ... (keeping the last good
  // animation)", the first is kept in error() and all of them in rejection().
  bool reload();
  // Plays another keyframes file from now on (the window's Clips menu): loads `path` like the
  // constructor and, when it is valid, makes it path() (watched and reloaded from then on, save_path()
  // back to path()) and logs "keyframes: opened FILE (N keys)". Invalid: nothing changes but error(),
  // which says why; returns false. Unsaved edits are dropped (the caller asks first: dirty()) and the
  // undo history starts again at the new file.
  bool open(std::filesystem::path path);

  const anim::Clip& clip() const { return player_.clip(); }
  // The skull's world matrix at time t of clip(), through the player's cursor sampler: the window's
  // per-frame call. Every change of clip() (reload or edit) rebuilds the sampler with it.
  glm::mat4 world(float t) { return player_.world(t); }
  // The pose behind world(t), from the same sampler (the overlay's live rotation read-out).
  anim::Pose pose(float t) { return player_.pose(t); }
  const std::filesystem::path& path() const { return path_; }
  // The last problem (load or edit), "" when there is none; shown in the overlay.
  const std::string& error() const { return error_; }
  // Counts every change of clip() (reload or edit), so the caller knows when to rebuild its clock.
  std::uint64_t generation() const { return generation_; }
  std::uint64_t reloads() const { return reloads_; }
  std::uint64_t rejected() const { return rejected_; }
  // The errors of the last rejected reload (empty until one is rejected).
  const std::vector<io::Diagnostic>& rejection() const { return rejection_; }

  // --- The overlay's keyframe table -----------------------------------------------------------------
  const std::vector<KeyRow>& rows() const { return rows_; }
  // The edited keys, one per row (clip().keys() unless an edit is invalid); empty, like clip().keys(),
  // for a clip without a keyframe view. The table's quaternion, Euler and arc columns read these.
  std::span<const anim::Keyframe> keys() const { return keys_; }
  // Edits need the keyframe view (anim::Clip::keys): a glTF clip whose tracks have their own times or
  // cubic segments is refused with error() saying so. Replaces row i and rebuilds the clip from the edited
  // keys. Only the fields that changed are converted back, so untouched keys stay bit-identical. An edit that
  // breaks the clip (times out of order, zero scale or axis) stays in the table and error() says why; the
  // animation keeps the last good clip. Each edit is an undo step, except that the edits of one drag or
  // one typed entry (the same non-zero `gesture`, one after another) make a single step.
  bool edit(std::size_t i, const KeyRow& row, std::uint64_t gesture = 0);
  // Inserts a key after row i (or at the start when the table is empty): halfway to the next key with
  // the pose sampled there, or one second after the last key with its pose; its values are rounded (time
  // to 1 ms, translation and scale to 1e-4, axis to 1e-4, degrees to 0.01) so that the file gets
  // "0.48", not "0.48000002", and the key plays exactly what is written.
  bool add_after(std::size_t i);
  // Takes back the undo step of `gesture` when it is the last one recorded (a typed entry cancelled with
  // Esc, whose value ImGui writes back as its format printed it, e.g. 0.123 for 0.12345): the table
  // before the entry comes back bit for bit and the step is gone (not redoable). False: nothing to take.
  bool cancel_gesture(std::uint64_t gesture);
  bool remove(std::size_t i);
  void set_loop(bool loop);
  bool loop() const { return loop_; }
  // The table differs from the file on disk: its rows, loop flag and author's forms are not those of the
  // last load, reload or save (a comparison of content, not of undo steps: undoing back to the saved
  // state, an entry cancelled or a value edited back to the file's is clean again).
  bool dirty() const;
  // One step back / forward in the table's history (false when there is none); the clip, the loop flag
  // and an edit's error come back with it.
  bool undo();
  bool redo();
  std::size_t undo_depth() const { return history_.depth(); }
  std::size_t redo_depth() const { return history_.redo_depth(); }
  std::uint64_t undone() const { return history_.undone(); }
  std::uint64_t redone() const { return history_.redone(); }
  // Writes the keys atomically to save_path(), in the author's form (io::write_authored: an unchanged
  // file comes back byte for byte, an edited key keeps its form, a new key takes skull.json's style),
  // then plays what was written; when save_path() differs from path(), the copy becomes path() (the file
  // watched from then on). Returns false and sets error() when the edited keys do not form a valid clip
  // (error() then names the rule: "save: keyframes[2].time: must be greater than keyframes[1].time
  // (2 <= 2) (nothing written)", also on the log), when save_path() is a glTF file (edits are not
  // written into glTF files) or the write fails (the file is then untouched).
  bool save();
  // Where save() writes: path() unless set, e.g. to a user copy so that the bundled file is never
  // rewritten.
  void set_save_path(std::filesystem::path p) { save_path_ = std::move(p); }
  const std::filesystem::path& save_path() const { return save_path_.empty() ? path_ : save_path_; }

 private:
  // One undo entry: everything the table shows and what plays.
  struct Snapshot {
    std::shared_ptr<const io::AuthoredFile> authored;
    std::vector<int> origin;
    std::vector<anim::Keyframe> keys;
    std::vector<KeyRow> rows;
    bool loop = true;
    std::string invalid;
    std::shared_ptr<const anim::Clip> clip;
  };
  // New clip from the file: keys, rows (from the author's forms in `text` when given) and generation.
  void adopt(anim::Clip c, const std::string* text);
  bool rebuild(std::uint64_t gesture = 0);  // clip from keys_ after an edit, as an undo step
  bool editable();                          // the clip has a keyframe view; else error() says why not
  Snapshot snapshot() const;
  void record(std::uint64_t gesture);  // the state as a new undo step (or into the gesture's one)
  void restore(const Snapshot& s);
  void mark_clean();  // the current state is what the file holds (after a load, reload or save)

  std::filesystem::path path_, save_path_;
  std::FILE* log_;
  assets::AnimationSelection selection_;
  std::shared_ptr<const io::AuthoredFile> authored_;  // the file as last read or written
  std::vector<int> origin_;                           // per row: its index in authored_->keys, -1 when added
  ClipPlayer player_;
  std::vector<anim::Keyframe> keys_;  // edited keys (== clip().keys() unless an edit is invalid)
  std::vector<KeyRow> rows_;
  bool loop_ = true;
  std::string invalid_;  // why the edited keys are not a clip (anim::ClipError's rule), "" when they are
  std::string error_;
  UndoHistory<Snapshot> history_{Snapshot{}};
  Snapshot clean_;             // the state the file on disk holds (dirty() compares with it)
  std::uint64_t gesture_ = 0;  // the gesture of the last recorded step (0: none to merge into)
  std::vector<io::Diagnostic> rejection_;
  std::uint64_t generation_ = 0, reloads_ = 0, rejected_ = 0;
};

KeyRow to_row(const anim::Keyframe& k);

}  // namespace qs::app
