// The window's bookkeeping of events for the report and the log: minimised episodes and their event
// waits (app/core/minimised_tracker.h), and the status line's log (app/core/status_log.h).
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "app/core/minimised_tracker.h"
#include "app/core/status_log.h"
#include "app/core/window_report.h"

namespace {

std::string read_all(std::FILE* f) {
  std::rewind(f);
  std::string s;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) s += buf;
  return s;
}

TEST(MinimisedTracker, EpisodesAndTheirWaits) {
  qs::app::WindowReport r;
  qs::app::MinimisedTracker t(nullptr);
  EXPECT_FALSE(t.update(false, r));
  EXPECT_TRUE(t.update(true, r));  // entered
  EXPECT_TRUE(r.minimised);
  t.count_wait(r);
  for (int i = 0; i < 2; ++i) {
    EXPECT_FALSE(t.update(true, r));  // still minimised: no change
    t.count_wait(r);
  }
  EXPECT_TRUE(t.update(false, r));  // left after 3 waits
  EXPECT_FALSE(r.minimised);
  EXPECT_FALSE(t.update(false, r));
  EXPECT_TRUE(t.update(true, r));
  t.count_wait(r);
  EXPECT_EQ(r.minimised_episodes, (std::vector<std::uint64_t>{3}));
  t.finish(r);  // quit while minimised: the episode so far counts
  EXPECT_EQ(r.minimised_episodes, (std::vector<std::uint64_t>{3, 1}));
  EXPECT_EQ(r.minimised_waits, 4u);
}

TEST(MinimisedTracker, FinishAddsNothingWhenNotMinimised) {
  qs::app::WindowReport r;
  qs::app::MinimisedTracker t(nullptr);
  t.update(true, r);
  t.count_wait(r);
  t.update(false, r);
  t.finish(r);
  EXPECT_EQ(r.minimised_episodes, (std::vector<std::uint64_t>{1}));
}

TEST(MinimisedTracker, LogsEnteringAndLeaving) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  qs::app::WindowReport r;
  qs::app::MinimisedTracker t(log);
  t.update(true, r);
  t.count_wait(r);
  t.count_wait(r);
  t.update(false, r);
  EXPECT_EQ(read_all(log), "window: minimised; waiting for events\nwindow: restored after 2 event waits\n");
  std::fclose(log);
}

TEST(StatusLog, EachNewMessageOnceAndOnlyEditErrors) {
  std::FILE* log = std::tmpfile();
  ASSERT_NE(log, nullptr);
  qs::app::StatusLog s(log);
  s.update("", "");
  s.update("MSAA 4x", "");
  s.update("MSAA 4x", "");                            // unchanged: not again
  s.update("", "keys.json:3:12: expected a number");  // a reload's error: LiveKeyframes logged it
  s.update("", "edit: key 2: times must increase");
  s.update("", "edit: key 2: times must increase");
  s.update("MSAA 4x", "");  // the same message after another one is new again
  EXPECT_EQ(read_all(log), "window: MSAA 4x\nwindow: edit: key 2: times must increase\nwindow: MSAA 4x\n");
  std::fclose(log);
}

}  // namespace
