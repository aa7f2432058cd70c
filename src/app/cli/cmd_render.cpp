// `quatskull render`: headless capture of one frame (--time) or a fixed-timestep sequence (--frames)
// to PNG, a video or a contact sheet (those two in render_media.cpp), optionally as the interpolation
// lab's compare grid (--compare). Never touches GLFW, works without DISPLAY.
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "anim/playback.h"
#include "app/cli/commands.h"
#include "app/cli/render_media.h"
#include "app/core/compare_options.h"
#include "app/core/exit_codes.h"
#include "app/core/gpu_run.h"
#include "app/core/output_check.h"
#include "app/core/scene_assets.h"
#include "media/png_writer.h"
#include "media/video_encode.h"
#include "render/capture.h"
#include "render/compare_grid.h"

namespace qs::app {
namespace {

struct RenderCliOptions {
  GpuCliOptions gpu;
  SceneCliOptions scene;
  double time = 0.0;
  std::string frames;  // "START:END:STEP"
  double fps = kDefaultFps;
  std::string out;
  bool print_driver_key = false;
  bool clean = false;
  std::string contact_sheet;  // with --frames: one PNG of the frames, labelled with their times
  int columns = 0;            // the sheet's columns; 0: about square
  std::string compare;        // --compare METHOD,...: the grid of methods (empty: the ordinary frame)
  bool compare_skin = false;  // --compare-skin: the grid of a skinned --model's LBS and DQS
};

constexpr long long kMaxSequenceFrames = 1000000;
// The video formats render writes (media/video_encode.h), as --out's errors list them.
constexpr const char* kVideoExtensions = ".mp4 (H.264), .webm (VP9), .gif";

struct FrameRange {
  long long start = 0, end = 0, step = 1;
};

bool parse_frames(const std::string& s, FrameRange& r) {
  long long v[3];
  const char* p = s.c_str();
  for (int i = 0; i < 3; ++i) {
    char* end = nullptr;
    if (*p < '0' || *p > '9') return false;
    v[i] = std::strtoll(p, &end, 10);
    if (end == p || v[i] > 100000000) return false;
    p = end;
    if (i < 2 && *p++ != ':') return false;
  }
  if (*p != '\0' || v[2] <= 0 || v[1] <= v[0]) return false;
  // At most kMaxSequenceFrames images (a million 800x600 PNGs is already ~400 GB): the shot list is
  // built up front, so an absurd range must be refused, not allocated.
  if ((v[1] - v[0] + v[2] - 1) / v[2] > kMaxSequenceFrames) return false;
  r = {v[0], v[1], v[2]};
  return true;
}

const CLI::Validator kFramesFormat(
    [](std::string& s) -> std::string {
      FrameRange r;
      return parse_frames(s, r) ? ""
                                : "expected START:END:STEP with 0 <= START < END, STEP > 0 and at most " +
                                      std::to_string(kMaxSequenceFrames) + " frames, got '" + s + "'";
    },
    "START:END:STEP");

// Files are named by frame number, so `--frames 120:122:1` writes frame_0120.png and frame_0121.png.
std::string frame_name(long long frame) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "frame_%04lld.png", frame);
  return buf;
}

bool has_png_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".png";
}

// The frame number of a file named frame_N.png, or -1.
long long frame_number(const std::string& name) {
  if (name.size() < 11 || name.rfind("frame_", 0) != 0 || name.substr(name.size() - 4) != ".png") return -1;
  const std::string digits = name.substr(6, name.size() - 10);
  if (digits.empty() || digits.size() > 12 || digits.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoll(digits);
}

// A problem with --out, in words that say what to give instead; "" when --out is fine. `code`: a name
// of the wrong kind (seq.png for a sequence, x.jpg) is a usage error (2); a path that does not suit
// what is on disk (a directory, a missing parent) is bad input (1).
std::string out_problem(const std::string& out, bool sequence, int& code) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path p(out);
  code = kExitUsage;
  if (sequence) {
    if (media::video_format_for(p)) return "";  // checked with the video's settings (render_media.cpp)
    if (has_png_extension(p))
      return "--out " + out +
             ": with --frames, --out is a directory that receives frame_NNNN.png files; "
             "give a directory name, e.g. --out frames";
    if (!p.extension().empty() && !fs::is_directory(p, ec))
      return "--out " + out + ": " + p.extension().string() +
             " is not a format render writes; with --frames give a video ending in " + kVideoExtensions +
             ", or a directory for frame_NNNN.png files (a directory name with a dot must exist already)";
    code = kExitBadInput;
    if (fs::exists(p, ec) && !fs::is_directory(p, ec))
      return "--out " + out +
             ": exists and is not a directory; with --frames give a directory, e.g. --out frames";
    const std::string why = output_folder_problem(p);  // a missing folder is created, an unwritable one not
    return why.empty() ? "" : "--out " + out + ": " + why;
  }
  code = kExitBadInput;
  if (fs::is_directory(p, ec))
    return "--out " + out + ": is a directory; for one frame give a file name, e.g. --out " +
           (p / "frame.png").string() + " (or use --frames START:END:STEP for a sequence into it)";
  // A FIFO, a device or /dev/stdout is written through as it is; only a file name must say .png.
  const bool special = fs::exists(p, ec) && !fs::is_regular_file(p, ec);
  if (!special && media::video_format_for(p)) {
    code = kExitUsage;
    return "--out " + out +
           ": a video needs a range of frames; add --frames START:END:STEP, e.g. --frames 0:480:1";
  }
  if (!special && !has_png_extension(p)) {
    code = kExitUsage;
    return "--out " + out + ": one frame is written as PNG; give a file name ending in .png, e.g. --out " +
           fs::path(p).replace_extension(".png").string() + " (with --frames: a video ending in " +
           kVideoExtensions + ")";
  }
  const std::string why = output_file_problem(p);
  return why.empty() ? "" : "--out " + out + ": " + why;
}

// frame_*.png files in `dir` that this run will not rewrite: removed with --clean, else a warning, so
// that a sequence never silently mixes with an older one.
void handle_stale_frames(const std::filesystem::path& dir, const FrameRange& r, bool clean) {
  std::vector<std::filesystem::path> stale;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const long long f = frame_number(entry.path().filename().string());
    const bool in_range = f >= r.start && f < r.end && (f - r.start) % r.step == 0;
    if (f >= 0 && !in_range) stale.push_back(entry.path());
  }
  if (stale.empty()) return;
  std::sort(stale.begin(), stale.end());
  if (clean) {
    for (const auto& f : stale) std::filesystem::remove(f);
    std::fprintf(stderr, "removed %zu old frame_*.png file%s from %s (--clean)\n", stale.size(),
                 stale.size() == 1 ? "" : "s", dir.string().c_str());
    return;
  }
  std::fprintf(stderr,
               "warning: %s already holds %zu frame_*.png file%s outside this range (e.g. %s); they are "
               "left as they are (pass --clean to remove them)\n",
               dir.string().c_str(), stale.size(), stale.size() == 1 ? "" : "s",
               stale.front().filename().string().c_str());
}

// Without a TTY (CI logs), a line every 10 % or every 5 s; with one, progress_bar() (render_media.h).
std::function<void(std::size_t, std::size_t)> progress_lines() {
  struct State {
    std::chrono::steady_clock::time_point last = std::chrono::steady_clock::now();
    std::size_t last_decile = 0;
  };
  auto st = std::make_shared<State>();
  return [st](std::size_t done, std::size_t total) {
    const auto now = std::chrono::steady_clock::now();
    const std::size_t decile = done * 10 / total;
    if (done == total || (decile == st->last_decile && now - st->last < std::chrono::seconds(5))) return;
    st->last_decile = decile;
    st->last = now;
    std::fprintf(stderr, "rendered %zu/%zu frames (%zu %%)\n", done, total, done * 100 / total);
    std::fflush(stderr);
  };
}

// What capture renders and where each frame goes: animation times and their PNG files, one each.
struct Frames {
  std::vector<float> times;
  std::vector<std::filesystem::path> files;
};

Frames sequence_frames(const RenderCliOptions& o, const anim::Clip& clip) {
  FrameRange r;
  parse_frames(o.frames, r);
  const std::filesystem::path dir(o.out);
  std::error_code ec;  // out_problem checked the folder; this is what can still happen (a full disk, a race)
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("--out " + o.out + ": cannot create the folder: " + ec.message());
  handle_stale_frames(dir, r, o.clean);
  Frames frames;
  for (long long f = r.start; f < r.end; f += r.step) {
    frames.times.push_back(
        anim::fixed_step_time(f, 1.0 / o.fps, clip.start_time(), clip.end_time(), clip.loop()));
    frames.files.push_back(dir / frame_name(f));
  }
  return frames;
}

// A video (--out loop.mp4) or a contact sheet (--contact-sheet sheet.png) of the --frames range, each
// frame the compare grid of `methods` when there are any (or of LBS | DQS with --compare-skin).
int run_media(const RenderCliOptions& o, const std::vector<anim::Method>& methods, const std::string& out,
              bool contact_sheet) {
  FrameRange range;
  parse_frames(o.frames, range);
  const bool tty = isatty(STDERR_FILENO);
  const MediaRequest r{o.gpu,   o.scene,       range.start, range.end, range.step,
                       o.fps,   out,           o.columns,   tty,       tty ? nullptr : progress_lines(),
                       methods, o.compare_skin};
  int code = kExitOk;
  const std::string why =
      contact_sheet ? contact_sheet_request_problem(r, code) : video_request_problem(r, code);
  if (!why.empty()) {
    std::fprintf(stderr, "quatskull render: %s\n", why.c_str());
    return code;
  }
  return contact_sheet ? render_contact_sheet(r) : render_video(r);
}

// False (with the message) when --size cannot hold a cell of at least kMinCellSide per method (or per
// skinning with --compare-skin).
bool grid_fits(const RenderCliOptions& o, const std::vector<anim::Method>& methods) {
  const std::size_t cells = o.compare_skin ? kCompareSkinModes.size() : methods.size();
  if (cells == 0) return true;
  const VkExtent2D e = parse_size(o.scene.size);
  if (!render::grid_layout(e.width, e.height, cells).cells.empty()) return true;
  std::fprintf(stderr, "quatskull render: --size %s is too small for %zu compare cells of at least %ux%u\n",
               o.scene.size.c_str(), cells, render::kMinCellSide, render::kMinCellSide);
  return false;
}

int run_render(const RenderCliOptions& o) {
  if (o.gpu.list_devices) return run_with_gpu(o.gpu, nullptr);
  if (o.print_driver_key)
    return run_with_gpu(o.gpu, [](gpu::Context& ctx) {
      std::printf("%s\n", ctx.driver_key().c_str());
      return static_cast<int>(kExitOk);
    });
  const bool sequence = !o.frames.empty();
  const std::vector<anim::Method> methods =
      o.compare.empty() ? std::vector<anim::Method>{} : parse_method_list(o.compare);
  if (const std::string why = compare_skin_usage_problem(o.compare_skin, o.compare, scene_model(o.scene));
      !why.empty()) {
    std::fprintf(stderr, "quatskull render: %s\n", why.c_str());
    return kExitUsage;
  }
  if (!o.contact_sheet.empty())
    return grid_fits(o, methods) ? run_media(o, methods, o.contact_sheet, true) : kExitUsage;
  if (o.out.empty()) {
    std::fprintf(stderr, "quatskull render: --out is required (a .png file, or a directory with --frames)\n");
    return kExitUsage;
  }
  int code = kExitOk;
  if (const std::string why = out_problem(o.out, sequence, code); !why.empty()) {
    std::fprintf(stderr, "quatskull render: %s\n", why.c_str());
    return code;
  }
  if (!grid_fits(o, methods)) return kExitUsage;
  if (sequence && media::video_format_for(o.out)) return run_media(o, methods, o.out, false);
  SceneAssets a = load_scene_assets(o.scene);
  require_skin_to_compare(o.compare_skin, scene_model(o.scene), a.skin != nullptr);
  const anim::Clip& clip = a.clip;
  Frames frames =
      sequence ? sequence_frames(o, clip)
               : Frames{{anim::wrap_time(o.time, clip.start_time(), clip.end_time(), clip.loop())}, {o.out}};
  return run_with_gpu(o.gpu, [&](gpu::Context& ctx) {
    const render::RendererOptions ro = renderer_options(o.scene);
    render::Renderer renderer(ctx, std::move(a.scene), a.textures, ro);
    if (renderer.samples() != ro.msaa)
      std::fprintf(stderr, "note: --msaa %u is not supported by this device; using %d\n", ro.msaa,
                   static_cast<int>(renderer.samples()));
    // Sequences trade a few per cent of file size for several times faster PNG encoding, so writing
    // keeps up with rendering (media/png_encode.h).
    media::PngFilesSink sink(std::move(frames.files), sequence ? media::PngEncoding::kPaethRuns
                                                               : media::PngEncoding::kBestFilterLevel6);
    const bool tty = isatty(STDERR_FILENO);
    const render::CaptureStats stats =
        render::capture(ctx, renderer, clip, frames.times, sink,
                        {.on_frame = sequence ? (tty ? progress_bar() : progress_lines()) : nullptr,
                         .compare = methods,
                         .palette = palette_source(a),
                         .skin = a.skin_mode,
                         .compare_skin = compare_skin_cells(o.compare_skin)});
    const VkExtent2D e = renderer.extent();
    std::fprintf(stderr, "wrote %zu frame%s (%ux%u) to %s in %.1f s\n", stats.frames,
                 stats.frames == 1 ? "" : "s", e.width, e.height, o.out.c_str(), stats.seconds);
    return static_cast<int>(kExitOk);
  });
}

// --compare and --compare-skin.
void add_compare_options(CLI::App& sub, RenderCliOptions& o) {
  sub.add_option(
         "--compare", o.compare,
         "Interpolation lab: a grid of views, one per method (" + method_names() +
             "), each the same scene and camera with the skull's rotation interpolated by that method "
             "and labelled, e.g. --compare slerp,nlerp,euler; with --frames every frame of the PNG "
             "sequence, video or contact sheet is the grid")
      ->check(method_list_check());
  sub.add_flag("--compare-skin", o.compare_skin,
               "Skinning lab: a skinned --model's pose twice in the compare grid, linear blend (LBS) and "
               "dual quaternions (DQS), labelled; each cell is the --skin lbs / dqs view at the cell's size "
               "(--skin is not used). Not with --compare; with --frames every frame of "
               "the PNG sequence, video or contact sheet is the grid");
}

}  // namespace

Command add_render_command(CLI::App& app) {
  auto opt = std::make_shared<RenderCliOptions>();
  Command c;
  c.sub = app.add_subcommand(
      "render",
      "Render the scene headless (no window, no DISPLAY needed) to PNG, a video or a contact sheet.\n"
      "  one frame:  quatskull render --time 2.5 --out frame.png\n"
      "  sequence:   quatskull render --frames 0:480:10 --out DIR   (DIR/frame_0000.png, frame_0010.png, "
      "...)\n"
      "  compare:    quatskull render --compare slerp,nlerp,euler --time 1 --out grid.png\n"
      "  skinnings:  quatskull render --compare-skin --model assets/models/twist_rig.glb --out lbs_dqs.png\n"
      "              (with --frames: PNGs, a video or a contact sheet of grids, e.g. --out lab.mp4)\n"
      "  video:      quatskull render --frames 0:480:1 --out loop.mp4   (.mp4 H.264, .webm VP9, .gif)\n"
      "  sheet:      quatskull render --frames 0:480:60 --contact-sheet sheet.png --columns 8\n"
      "A video plays in real time: its frame rate is --fps / STEP. H.264 and VP9 need an even --size.\n"
      "Sequence files are named by frame number: --frames 120:122:1 writes frame_0120.png, frame_0121.png.\n"
      "Progress goes to stderr (a bar on a terminal, a line every 10 % otherwise), then a summary line\n"
      "`wrote N frames (WxH) to OUT in S s`.\n"
      "Times wrap into the clip when it loops. Exit codes: 0 ok, 1 bad input or validation messages,\n"
      "2 usage error, 3 no usable Vulkan device.");
  c.sub->add_option("-t,--time", opt->time, "Animation time in seconds for a single frame")
      ->check(seconds_check());
  c.sub
      ->add_option("--frames", opt->frames,
                   "Frame numbers START:END:STEP (END exclusive) at a fixed timestep of 1/--fps seconds")
      ->check(kFramesFormat)
      ->excludes("--time");
  c.sub->add_option("--fps", opt->fps, "Simulation rate for --frames")
      ->capture_default_str()
      ->check(number_check(1, 10000, NumberKind::Real, "FPS"));
  c.sub->add_option(
      "-o,--out", opt->out,
      "Output .png file, or with --frames a directory (created if missing) for frame_NNNN.png, or a "
      "video: .mp4 (H.264), .webm (VP9), .gif (one palette, dithered)");
  add_compare_options(*c.sub, *opt);
  c.sub->add_flag("--clean", opt->clean,
                  "With --frames: first remove DIR's frame_*.png files outside the new range (without it "
                  "they are kept and a warning names them)");
  auto* sheet = c.sub
                    ->add_option("--contact-sheet", opt->contact_sheet,
                                 "With --frames: one PNG of every frame in a grid, its time printed under it")
                    ->needs("--frames")
                    ->excludes("--out");
  c.sub->add_option("--columns", opt->columns, "The contact sheet's columns (default: about square)")
      ->check(number_check(1, 1000, NumberKind::Integer, "N"))
      ->needs(sheet);
  c.sub->add_flag(
      "--print-driver-key", opt->print_driver_key,
      "Print the driver key that golden images are stored under (e.g. lvp-mesa22.3.6-llvm15), then exit");
  add_scene_options(*c.sub, opt->scene);
  add_gpu_options(*c.sub, opt->gpu);
  c.run = [opt] { return run_render(*opt); };
  return c;
}

}  // namespace qs::app
