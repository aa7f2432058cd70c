// What a window run did, as data: `quatskull --report FILE.json` writes it so tests (and people) read
// facts instead of log wording. The window rewrites the file (atomically) at events a test may wait for
// — the first frame, each reload attempt, entering and leaving the minimised state — with
// "complete": false, and once more at exit with "complete": true and the exit code.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/diagnostic.h"
#include "render/compare_grid.h"

namespace qs::app {

struct WindowReport {
  struct Size {
    std::uint32_t width = 0, height = 0;
  };
  // A reload attempt: when it happened and what played afterwards.
  struct Reload {
    std::uint64_t frame = 0;             // frames presented before it
    double animation_time = 0.0;         // clip time at that moment
    std::size_t keys = 0;                // keys of the clip playing after it (the old clip after a rejection)
    std::vector<io::Diagnostic> errors;  // rejections: every error, each with file:line:col
  };
  struct Screenshot {
    std::string path;
    Size size;
    bool overlay = false;  // as shown, overlay included (--screenshot-with-overlay)
  };
  // An overlay panel's rectangle in window pixels, as drawn in the last frame with the panels shown.
  struct Panel {
    std::string name;
    double x = 0, y = 0, width = 0, height = 0;
  };
  struct MsaaChange {
    std::uint32_t requested = 1, samples = 1;  // F2's request and what the device gave
  };
  // Frame intervals (one frame's start to the next's: drawing, presenting and waiting included).
  struct FrameTimes {
    std::uint64_t frames = 0;  // intervals the median is over
    double median_ms = 0.0;
  };
  // How the renderer drew the frames (render::FramePath), and how many used trilinear filtering.
  struct SceneFrames {
    std::uint64_t cached = 0;   // the static layer copied in, only the skull drawn
    std::uint64_t redrawn = 0;  // the static layer drawn into the cache first
    std::uint64_t direct = 0;   // every object drawn (--no-static-cache, or the camera moving)
    std::uint64_t trilinear = 0;
  };

  bool complete = false;  // false: a snapshot taken while running
  std::optional<int> exit_code;
  std::uint64_t frames_presented = 0;
  std::vector<Size> swapchain_recreations;        // the size after each recreation
  std::uint64_t minimised_waits = 0;              // blocking event waits while minimised, all episodes
  std::vector<std::uint64_t> minimised_episodes;  // the waits of each minimised episode, in order
  bool minimised = false;                         // minimised when this was written
  std::vector<Reload> reloads;                    // accepted
  std::vector<Reload> rejections;                 // rejected: the last good clip kept playing
  std::vector<Screenshot> screenshots;  // queued; written, in a complete report (a failed write exits 1)
  std::vector<MsaaChange> msaa_changes;
  std::optional<std::uint32_t> validation_messages;  // with --validate
  // Device memory at the last snapshot: gpu::Allocator's live blocks and sub-allocations.
  struct Memory {
    std::uint64_t blocks = 0, dedicated_blocks = 0, block_bytes = 0, allocations = 0, allocated_bytes = 0;
  } memory;
  bool static_cache = true;      // false with --no-static-cache
  bool interactive = true;       // trilinear filtering while the camera moves, at exit
  FrameTimes frame_time;         // every frame
  FrameTimes frame_time_still;   // frames whose camera did not move
  FrameTimes frame_time_moving;  // frames drawn while the camera moved
  SceneFrames scene_frames;
  // Idling (core/idle_gate.h): loop iterations that waited for events instead of drawing, and the
  // process's CPU time (getrusage: user + system, every thread) and wall time over the run so far, and
  // both as they were when the first frame was presented (the steady state's CPU leaves start-up out).
  struct Idle {
    std::uint64_t frames_skipped = 0;
    double cpu_seconds = 0.0, wall_seconds = 0.0;
    double first_frame_cpu_seconds = 0.0, first_frame_wall_seconds = 0.0;
  } idle;
  double animation_time = 0.0;
  Size final_size;
  // Compare mode (the interpolation lab) in the last frame: the methods shown, in cell order (empty:
  // off), and the grid cells the renderer drew (0: off, or a window too small for the grid).
  std::vector<std::string> compare_methods;
  std::uint64_t compare_cells = 0;
  // The editor (issue 21): why the run ended ("quit": Esc or its prompt answered, "quit-after",
  // "closed": the close button, "signal"; "" while it runs), whether the keyframe table had unsaved
  // edits then (or at the snapshot), how many unsaved-edits prompts were shown, and the undo history:
  // steps that undo can go back now, undo and redo steps taken over the run.
  std::string exit_reason;
  bool unsaved_edits = false;
  std::uint64_t prompts = 0;
  struct Undo {
    std::uint64_t depth = 0, undone = 0, redone = 0;
  } undo;
  Size overlay_viewport;      // the window size the panels below were laid out in
  std::vector<Panel> panels;  // empty until a frame drew the panels
  // "layout" (issue 21), at the last frame: each compare cell as x, y, width, height in window pixels
  // (empty outside compare mode), the grid's area, and whether the panels above were shown in it (Tab hides
  // them).
  std::vector<std::array<std::uint32_t, 4>> layout_cells;
  std::array<std::uint32_t, 4> layout_grid{};  // the area the cells were laid out in (FrameInput::grid_area)
  bool panels_shown = false;
  // The clip playing (the file, where Save writes, its keys and length), as of the last snapshot.
  struct Clip {
    std::string path, save_path;
    std::uint64_t keys = 0;
    double start = 0.0, end = 0.0;
    std::string model;  // the model drawn: --model, a bundled clip's (twist: the rig), "" the skull
  } clip;
};

// The process's CPU time (getrusage, every thread: lavapipe's too) and the wall time since `start`, with
// `skipped` idle iterations, into r.idle.
void fill_idle(WindowReport& r, std::uint64_t skipped, std::chrono::steady_clock::time_point start);

// The last frame's layout: the cells of `count` methods in `grid_area` (render::grid_layout; width 0:
// none), and whether the panels were shown.
void report_layout(WindowReport& r, const render::CellRect& grid_area, std::size_t count, bool panels_shown);

// The report as a JSON object (keys in a fixed order, two-space indented, a newline at the end).
std::string to_json(const WindowReport& r);
// to_json's top-level fields with a few words each, in its order: the --report option's help (a test
// holds the two together, so the help lists exactly what the report writes).
std::string report_fields_help();
// Writes to_json(r) to `path` through base::write_file_atomically: readers see the previous version or
// this one, never a partial file. Throws std::runtime_error naming the path.
void write_report(const std::filesystem::path& path, const WindowReport& r);

}  // namespace qs::app
