// Videos and contact sheets from `render --frames` (see render_media.h).
#include "app/cli/render_media.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <vector>

#include "anim/playback.h"
#include "app/core/exit_codes.h"
#include "app/core/gpu_run.h"
#include "app/core/scene_assets.h"
#include "base/format_number.h"
#include "render/capture.h"
#include "render/contact_sheet.h"
#include "render/video_file.h"

namespace qs::app {
namespace {

namespace fs = std::filesystem;

std::size_t frame_count(const MediaRequest& r) {
  return std::size_t((r.end - r.start + r.step - 1) / r.step);
}

// The video plays the clip in real time: frames are STEP / --fps seconds apart, so the frame rate is
// fps / STEP, as an exact fraction when --fps has at most three decimals.
render::VideoSettings video_settings(const MediaRequest& r) {
  const VkExtent2D e = parse_size(r.scene.size);
  long long num = std::llround(r.fps * 1000.0), den = 1000LL * r.step;
  const long long g = std::gcd(num, den);
  num /= g;
  den /= g;
  while (num > 1000000 || den > 1000000) num = (num + 1) / 2, den = (den + 1) / 2;
  return {*render::video_format_for(r.out), e.width, e.height, int(num), int(den)};
}

// A file the command will write: its folder must exist, and it must not be a directory.
std::string file_out_problem(const std::string& flag, const std::string& out, int& code) {
  std::error_code ec;
  const fs::path p(out);
  code = kExitBadInput;
  if (fs::is_directory(p, ec)) return flag + " " + out + ": is a directory; give a file name";
  const fs::path parent = p.parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    return flag + " " + out + ": the directory " + parent.string() +
           " does not exist; create it first (mkdir -p " + parent.string() + ") or give another path";
  return "";
}

// Without labels (before the clip is loaded) the sheet is as small as it can be: a first check.
render::ContactSheetLayout sheet_layout(const MediaRequest& r, const std::vector<std::string>& labels) {
  const VkExtent2D e = parse_size(r.scene.size);
  return render::contact_sheet_layout(
      e.width, e.height, labels.empty() ? std::vector<std::string>(frame_count(r)) : labels, r.columns);
}

bool has_png_extension(const fs::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".png";
}

// The scene and one shot per frame of the range (frame i of the range is shot i).
struct Prepared {
  SceneAssets assets;
  std::vector<render::Shot> shots;
};

Prepared prepare(const MediaRequest& r) {
  Prepared p{load_scene_assets(r.scene), {}};
  const anim::Clip& clip = p.assets.clip;
  for (long long f = r.start; f < r.end; f += r.step)
    p.shots.push_back(
        {anim::fixed_step_time(f, 1.0 / r.fps, clip.start_time(), clip.end_time(), clip.loop()), {}});
  return p;
}

// Renders the shots into `sink`, then calls summary(seconds); returns run_with_gpu's exit code.
int render_shots(const MediaRequest& r, Prepared& p, render::FrameSink& sink,
                 const std::function<void(double)>& summary) {
  return run_with_gpu(r.gpu, [&](gpu::Context& ctx) {
    const render::RendererOptions ro = renderer_options(r.scene);
    render::Renderer renderer(ctx, std::move(p.assets.scene), p.assets.textures, ro);
    if (renderer.samples() != ro.msaa)
      std::fprintf(stderr, "note: --msaa %u is not supported by this device; using %d\n", ro.msaa,
                   static_cast<int>(renderer.samples()));
    const render::CaptureStats stats = render::capture(
        ctx, renderer, p.assets.clip, p.shots,
        {.progress = r.progress_bar, .on_frame = r.on_frame, .sink = &sink, .compare = r.compare});
    summary(stats.seconds);
    return static_cast<int>(kExitOk);
  });
}

}  // namespace

std::string video_request_problem(const MediaRequest& r, int& code) {
  if (std::string why = file_out_problem("--out", r.out, code); !why.empty()) return why;
  code = kExitUsage;
  const std::string why = render::video_settings_problem(video_settings(r), frame_count(r));
  return why.empty() ? "" : "--out " + r.out + ": " + why;
}

std::string contact_sheet_request_problem(const MediaRequest& r, int& code) {
  code = kExitUsage;
  const fs::path p(r.out);
  if (!has_png_extension(p))
    return "--contact-sheet " + r.out + ": a contact sheet is a PNG; give a file name ending in .png, e.g. " +
           "--contact-sheet " + fs::path(p).replace_extension(".png").string();
  if (std::string why = file_out_problem("--contact-sheet", r.out, code); !why.empty()) return why;
  code = kExitUsage;
  const std::string why = render::contact_sheet_problem(sheet_layout(r, {}));
  return why.empty() ? "" : "--contact-sheet " + r.out + ": " + why;
}

int render_video(const MediaRequest& r) {
  const render::VideoSettings s = video_settings(r);
  if (const std::string note = render::video_settings_note(s); !note.empty())
    std::fprintf(stderr, "%s\n", note.c_str());
  Prepared p = prepare(r);
  render::VideoFileSink sink(r.out, s);
  return render_shots(r, p, sink, [&](double seconds) {
    const double kib = double(sink.bytes_written()) / 1024.0;
    char size[32];
    std::snprintf(size, sizeof size, kib < 1024 ? "%.0f KiB" : "%.1f MiB", kib < 1024 ? kib : kib / 1024.0);
    std::fprintf(stderr, "wrote %zu frames (%ux%u, %s, %s fps) to %s (%s) in %.1f s\n", p.shots.size(),
                 s.width, s.height, render::codec_label(s.format),
                 base::significant(render::playback_fps(s), base::kMessageDigits).c_str(), r.out.c_str(),
                 size, seconds);
  });
}

int render_contact_sheet(const MediaRequest& r) {
  Prepared p = prepare(r);
  std::vector<std::string> labels;
  for (const render::Shot& shot : p.shots) labels.push_back(render::time_label(shot.time));
  const render::ContactSheetLayout l = sheet_layout(r, labels);
  if (const std::string why = render::contact_sheet_problem(l); !why.empty()) {
    std::fprintf(stderr, "quatskull render: --contact-sheet %s: %s\n", r.out.c_str(), why.c_str());
    return kExitUsage;
  }
  render::ContactSheetSink sink(r.out, l, labels);
  return render_shots(r, p, sink, [&](double seconds) {
    std::fprintf(stderr, "wrote a contact sheet of %zu frames (%d x %d, %llux%llu px) to %s in %.1f s\n",
                 l.count, l.columns, l.rows, static_cast<unsigned long long>(l.width),
                 static_cast<unsigned long long>(l.height), r.out.c_str(), seconds);
  });
}

}  // namespace qs::app
