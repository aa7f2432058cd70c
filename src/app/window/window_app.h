// The window front end: GLFW window + swapchain + renderer + overlay, the controls, live keyframes, the
// run report, and the scripted-run options the tests use.
#pragma once

#include <stdexcept>
#include <string>

#include "app/core/cli_options.h"

namespace qs::app {

struct WindowOptions {
  GpuCliOptions gpu;
  SceneCliOptions scene;  // --size is the initial window size
  double time = 0.0;      // --time: start time
  bool time_given = false;
  bool paused = false;          // --paused
  long long frames = 0;         // --frames N: exit 0 after N presented frames (0: run until Esc)
  std::string screenshot;       // --screenshot FILE: the last presented frame's scene, as PNG
  bool no_vsync = false;        // --no-vsync: MAILBOX, else IMMEDIATE
  bool no_overlay = false;      // --no-overlay: start with the panels hidden
  bool no_interactive = false;  // --no-interactive: anisotropic filtering even while the camera moves
  std::string compare;          // --compare METHOD,...: start in compare mode with these methods
  bool compare_skin = false;    // --compare-skin: start with a skinned --model's LBS | DQS (key L)
  std::string report;           // --report FILE.json: what the run did (core/window_report.h)
  bool no_idle = false;         // --no-idle: draw every iteration even with nothing changing
  // Hidden test hooks (not in --help; documented in docs and tests/window):
  std::string script;               // --script-window "F:WxH,F:iconify=MS,..." (see core/window_script.h)
  double quit_after_seconds = 0.0;  // --quit-after-seconds S: exit 0 after S s of wall time (0: never)
  std::string
      screenshot_with_overlay;  // --screenshot-with-overlay FILE: last frame as shown, overlay included
};

// The chosen Vulkan device cannot present to the window's surface (exit 1; main adds which option helps).
struct NoPresentError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Runs the window until Esc / close / SIGINT / SIGTERM / --frames and returns 0, or 1 when --validate
// counted messages. Throws NoDisplayError (exit 4), gpu::NoDeviceError (exit 3), NoPresentError and any
// other error (exit 1); see cli/main.cpp.
int run_window(const WindowOptions& o);

}  // namespace qs::app
