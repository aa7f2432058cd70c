// The desktop demo: window + swapchain + renderer + overlay, the controls, live keyframes, and the
// scripted-run options the tests use.
#pragma once

#include <string>

#include "app/core/scene_assets.h"

namespace qs::app {

struct WindowOptions {
  GpuCliOptions gpu;
  SceneCliOptions scene;  // --size is the initial window size
  double time = 0.0;      // --time: start time
  bool time_given = false;
  bool paused = false;      // --paused
  long long frames = 0;     // --frames N: exit 0 after N presented frames (0: run until Esc)
  std::string screenshot;   // --screenshot FILE: the last presented frame's scene, as PNG
  bool no_vsync = false;    // --no-vsync: MAILBOX, else IMMEDIATE
  bool no_overlay = false;  // --no-overlay: start with the panels hidden
  // Hidden test hooks (not in --help; documented in docs and tests/window):
  std::string script;  // --script-window "F:WxH,F:iconify=MS,..." (see demo_script.h)
  std::string
      screenshot_with_overlay;  // --screenshot-with-overlay FILE: last frame as shown, overlay included
};

// Runs the window until Esc / close / --frames. Exit codes: 0 ok, 1 bad input or validation messages,
// 3 no Vulkan device, 4 no display.
int run_window(const WindowOptions& o);

}  // namespace qs::app
