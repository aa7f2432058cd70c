// `render`'s outputs other than PNG files, kept apart from cmd_render.cpp's option handling: a video
// (--frames ... --out loop.mp4 / .webm / .gif) and a contact sheet (--frames ... --contact-sheet s.png),
// either of them made of compare grids with --compare or --compare-skin.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "anim/compare.h"
#include "app/core/cli_options.h"

namespace qs::app {

struct MediaRequest {
  GpuCliOptions gpu;
  SceneCliOptions scene;
  long long start = 0, end = 0, step = 1;  // the --frames range (END exclusive), already checked
  double fps = kDefaultFps;
  std::string out;                                         // the video or the contact sheet's PNG
  int columns = 0;                                         // contact sheet: 0 picks about square
  bool progress_bar = false;                               // stderr is a terminal
  std::function<void(std::size_t, std::size_t)> on_frame;  // else: progress lines
  std::vector<anim::Method> compare;  // non-empty: every frame is this compare grid (size checked)
  bool compare_skin = false;          // --compare-skin (not with compare): every frame is LBS | DQS
};

// A progress bar redrawn in place on stderr (a terminal): capture's on_frame with (done, total).
std::function<void(std::size_t, std::size_t)> progress_bar();

// "" when the request can be rendered, else why, with the exit code in `code` (2: the options do not
// go together, e.g. an odd --size for H.264; 1: the path does not suit what is on disk). Checked before
// any asset or GPU work.
std::string video_request_problem(const MediaRequest& r, int& code);
std::string contact_sheet_request_problem(const MediaRequest& r, int& code);

// Render the range into the video / the sheet; the file appears only when all of it succeeded.
int render_video(const MediaRequest& r);
int render_contact_sheet(const MediaRequest& r);

}  // namespace qs::app
