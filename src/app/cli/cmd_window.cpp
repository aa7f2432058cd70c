// The window (no sub-command): its options on the root app, the controls in --help.
#include <climits>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>

#include "app/cli/commands.h"
#include "app/core/compare_options.h"
#include "app/core/exit_codes.h"
#include "app/core/output_check.h"
#include "app/core/scene_assets.h"
#include "app/core/window_report.h"
#include "app/window/overlay_panels.h"
#include "app/window/window_app.h"

namespace qs::app {

namespace {
// The files the window writes, checked before it opens: a --screenshot into a folder that does not
// exist would otherwise fail at exit, after every frame has run. "" when all can be written.
std::string window_output_problem(const WindowOptions& o) {
  const std::pair<const char*, const std::string*> outputs[] = {
      {"--screenshot", &o.screenshot},
      {"--screenshot-with-overlay", &o.screenshot_with_overlay},
      {"--report", &o.report}};
  for (const auto& [flag, file] : outputs)
    if (!file->empty())
      if (const std::string why = output_file_problem(*file); !why.empty())
        return std::string(flag) + " " + *file + ": " + why;
  return "";
}

int run_window_checked(const WindowOptions& o) {
  if (const std::string why = compare_skin_usage_problem(o.compare_skin, o.compare, scene_model(o.scene));
      !why.empty()) {
    std::fprintf(stderr, "quatskull: %s\n", why.c_str());
    return kExitUsage;
  }
  if (const std::string why = o.gpu.list_devices ? "" : window_output_problem(o); !why.empty()) {
    std::fprintf(stderr, "quatskull: %s\n", why.c_str());
    return kExitBadInput;
  }
  return run_window(o);
}

// Hidden test hooks (empty group): see src/app/core/window_script.h and tests/window/.
void add_test_hooks(CLI::App& app, WindowOptions& o) {
  app.add_option("--script-window", o.script, "test hook: F:WxH,F:iconify=MS,F:restore")->group("");
  app.add_option("--quit-after-seconds", o.quit_after_seconds,
                 "test/bench hook: exit 0 after S seconds, idle or drawing")
      ->check(seconds_check())
      ->group("");
  app.add_option("--screenshot-with-overlay", o.screenshot_with_overlay,
                 "test/docs hook: save the last frame as shown, overlay included")
      ->group("");
}
}  // namespace

std::function<int()> add_window_options(CLI::App& app) {
  auto o = std::make_shared<WindowOptions>();
  const char* g = "Window (no sub-command)";
  app.add_option("--time", o->time, "Start the animation at this time (seconds; wraps like `render --time`)")
      ->check(seconds_check())
      ->group(g)
      ->each([o](const std::string&) { o->time_given = true; });
  app.add_flag("--paused", o->paused, "Start paused (stay at --time)")->group(g);
  // --frames N is the older spelling, kept for scripts; --quit-after does not read like render's A:B:S.
  app.add_option("--quit-after,--frames", o->frames, "Exit 0 after N presented frames (also --frames N)")
      ->check(number_check(1, INT_MAX, NumberKind::Integer, "N"))
      ->group(g);
  app.add_option("--screenshot", o->screenshot,
                 "On exit (or after --quit-after), save the last presented frame's scene as PNG, without the "
                 "overlay (the same capture as `render`)")
      ->group(g);
  app.add_flag("--no-vsync", o->no_vsync, "Present with MAILBOX (or IMMEDIATE) instead of FIFO")->group(g);
  app.add_flag("--no-overlay", o->no_overlay, "Start with the overlay panels hidden (Tab shows them)")
      ->group(g);
  app.add_flag("--no-interactive", o->no_interactive,
               "Start with interactive mode off: anisotropic filtering also while the camera moves (I "
               "toggles it; on, a moving camera draws with trilinear filtering, about twice as fast on a "
               "software renderer)")
      ->group(g);
  app.add_option("--compare", o->compare,
                 "Start in compare mode (key C) showing these interpolation methods side by side (" +
                     method_names() + "), e.g. --compare slerp,nlerp,euler")
      ->check(method_list_check())
      ->group(g);
  app.add_flag("--compare-skin", o->compare_skin,
               "Start with a skinned --model's pose twice side by side (key L): linear blend (LBS) and dual "
               "quaternions (DQS). Not with --compare")
      ->group(g);
  app.add_option("--report", o->report,
                 "Write what the run did as JSON, rewritten at events while running and complete at exit; "
                 "its fields: " +
                     report_fields_help())
      ->group(g);
  app.add_flag("--no-idle", o->no_idle,
               "Draw every frame even when nothing changes (by default a paused window with a still camera "
               "and no input stops drawing and waits for events; runs with --quit-after never idle)")
      ->group(g);
  add_test_hooks(app, *o);
  add_scene_options(app, o->scene);
  add_gpu_options(app, o->gpu);
  for (CLI::Option* opt :
       {app.get_option("--size"), app.get_option("--msaa"), app.get_option("--model"),
        app.get_option("--keyframes"), app.get_option("--animation"), app.get_option("--node"),
        app.get_option("--no-static-cache"), app.get_option("--validate"), app.get_option("--list-devices"),
        app.get_option("--device")})
    opt->group(g);
  app.get_option("--size")->description("Initial window size WxH (the --screenshot has the window's size)");
  app.footer(
      std::string("Window controls:\n") + kControlsHelp +
      "\nThe keyframes file is watched: saving it reloads the animation (an invalid file keeps the last\n"
      "good one and shows the error). Without a display the window exits with code 4.");
  return [o] { return run_window_checked(*o); };
}

}  // namespace qs::app
