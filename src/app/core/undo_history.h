// Undo and redo as a list of whole snapshots (the editor's keys are a few hundred bytes, so a copy per
// step is simpler and safer than inverse operations): entries[0..cursor] can be gone back to, the
// entries after the cursor redone until a new step drops them. A bounded list: the oldest step goes
// when it is full. Each entry has a serial, so "the state on disk" is one entry (mark_clean) and
// dirty() is a comparison, right after any number of undos and redos. Plain data, no ImGui.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>

namespace qs::app {

// At least 100 undo steps (issue 21); the snapshots are small.
inline constexpr std::size_t kUndoSteps = 256;

template <class T>
class UndoHistory {
 public:
  // Starts with `initial` as the only entry, which is also the clean one (the file as read).
  explicit UndoHistory(T initial, std::size_t steps = kUndoSteps) : steps_(steps < 1 ? 1 : steps) {
    entries_.push_back({std::move(initial), next_serial_++});
    clean_ = entries_.back().serial;
  }

  // A new step after the current entry: the redo entries go; the oldest goes beyond `steps`.
  void record(T state) {
    entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(cursor_ + 1), entries_.end());
    entries_.push_back({std::move(state), next_serial_++});
    if (entries_.size() > steps_ + 1) entries_.pop_front();
    cursor_ = entries_.size() - 1;
  }
  // The current entry changes without a new step: the frames of one drag are one step, and a save
  // stores the same table as the file now reads (the redo entries stay).
  void replace(T state) { entries_[cursor_] = {std::move(state), next_serial_++}; }
  // Back one step / forward one step: the entry to restore, or nullptr when there is none.
  const T* undo() {
    if (cursor_ == 0) return nullptr;
    ++undone_;
    return &entries_[--cursor_].state;
  }
  const T* redo() {
    if (cursor_ + 1 >= entries_.size()) return nullptr;
    ++redone_;
    return &entries_[++cursor_].state;
  }
  // Back one step and forget it (not redoable, not counted as an undo): a cancelled text entry's step.
  const T* drop() {
    if (cursor_ == 0) return nullptr;
    entries_.erase(entries_.begin() + static_cast<std::ptrdiff_t>(cursor_), entries_.end());
    --cursor_;
    return &entries_[cursor_].state;
  }
  const T& current() const { return entries_[cursor_].state; }
  // The current entry is what the file on disk holds (after a load, reload or save).
  void mark_clean() { clean_ = entries_[cursor_].serial; }
  bool dirty() const { return entries_[cursor_].serial != clean_; }

  std::size_t depth() const { return cursor_; }  // steps undo can go back
  std::size_t redo_depth() const { return entries_.size() - 1 - cursor_; }
  std::uint64_t undone() const { return undone_; }  // undo() calls that went back, over the run
  std::uint64_t redone() const { return redone_; }

 private:
  struct Entry {
    T state;
    std::uint64_t serial = 0;
  };
  std::size_t steps_;
  std::deque<Entry> entries_;
  std::size_t cursor_ = 0;
  std::uint64_t next_serial_ = 0, clean_ = 0, undone_ = 0, redone_ = 0;
};

}  // namespace qs::app
