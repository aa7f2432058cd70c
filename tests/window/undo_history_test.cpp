// UndoHistory: steps back and forward in order, redo entries dropped by a new step, the bound on the
// number of steps, drags merged into one step, and dirty() following the entry marked clean.
#include <gtest/gtest.h>

#include <string>

#include "app/core/undo_history.h"

namespace {

using qs::app::UndoHistory;

TEST(UndoHistory, UndoAndRedoWalkTheStepsInOrder) {
  UndoHistory<int> h(0);
  EXPECT_EQ(h.undo(), nullptr);  // nothing to undo yet
  for (int i = 1; i <= 3; ++i) h.record(i);
  EXPECT_EQ(h.depth(), 3u);
  EXPECT_EQ(*h.undo(), 2);
  EXPECT_EQ(*h.undo(), 1);
  EXPECT_EQ(*h.redo(), 2);
  EXPECT_EQ(*h.redo(), 3);
  EXPECT_EQ(h.redo(), nullptr);
  EXPECT_EQ(h.undone(), 2u);
  EXPECT_EQ(h.redone(), 2u);
  EXPECT_EQ(h.current(), 3);
}

TEST(UndoHistory, ANewStepDropsTheRedoEntries) {
  UndoHistory<std::string> h("a");
  h.record("b");
  h.record("c");
  h.undo();
  h.undo();
  EXPECT_EQ(h.redo_depth(), 2u);
  h.record("x");
  EXPECT_EQ(h.redo_depth(), 0u);
  EXPECT_EQ(h.redo(), nullptr);
  EXPECT_EQ(*h.undo(), "a");
}

TEST(UndoHistory, KeepsAtMostItsStepsAndAtLeastAHundred) {
  EXPECT_GE(qs::app::kUndoSteps, 100u);
  UndoHistory<int> h(0, 150);
  for (int i = 1; i <= 200; ++i) h.record(i);
  EXPECT_EQ(h.depth(), 150u);
  int last = 200;
  while (const int* v = h.undo()) {
    EXPECT_EQ(*v, last - 1);
    last = *v;
  }
  EXPECT_EQ(last, 50);  // the 50 oldest steps were dropped
}

TEST(UndoHistory, ReplaceMergesIntoTheCurrentStep) {
  UndoHistory<int> h(0);
  h.record(1);
  h.replace(2);  // the same drag, a later frame
  h.replace(3);
  EXPECT_EQ(h.depth(), 1u);
  EXPECT_EQ(*h.undo(), 0);
  EXPECT_EQ(*h.redo(), 3);
  h.undo();
  h.replace(-1);  // in the middle (a save after undo): the step after it can still be redone
  EXPECT_EQ(*h.redo(), 3);
}

TEST(UndoHistory, DirtyIsAnyEntryButTheCleanOne) {
  UndoHistory<int> h(0);
  EXPECT_FALSE(h.dirty());
  h.record(1);
  EXPECT_TRUE(h.dirty());
  h.undo();
  EXPECT_FALSE(h.dirty());  // back to what the file holds
  h.redo();
  h.mark_clean();  // saved
  EXPECT_FALSE(h.dirty());
  h.undo();
  EXPECT_TRUE(h.dirty());  // the file now holds step 1, not the start
  h.redo();
  h.replace(5);  // a changed entry is not the saved one, even in the same place
  EXPECT_TRUE(h.dirty());
}

}  // namespace
