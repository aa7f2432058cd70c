// Videos and contact sheets from `render --frames` (see render_media.h).
#include "app/cli/render_media.h"

#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <vector>

#include "anim/playback.h"
#include "app/core/compare_options.h"
#include "app/core/exit_codes.h"
#include "app/core/gpu_run.h"
#include "app/core/output_check.h"
#include "app/core/scene_assets.h"
#include "base/format_number.h"
#include "media/config.h"
#include "media/contact_sheet.h"
#include "media/video_file.h"
#include "render/capture.h"

namespace qs::app {
namespace {

namespace fs = std::filesystem;

std::size_t frame_count(const MediaRequest& r) {
  return std::size_t((r.end - r.start + r.step - 1) / r.step);
}

// The video plays the clip in real time: frames are STEP / --fps seconds apart, so the frame rate is
// fps / STEP, as an exact fraction when --fps has at most three decimals.
media::VideoSettings video_settings(const MediaRequest& r) {
  const VkExtent2D e = parse_size(r.scene.size);
  long long num = std::llround(r.fps * 1000.0), den = 1000LL * r.step;
  const long long g = std::gcd(num, den);
  num /= g;
  den /= g;
  while (num > 1000000 || den > 1000000) num = (num + 1) / 2, den = (den + 1) / 2;
  return {*media::video_format_for(r.out), e.width, e.height, int(num), int(den)};
}

// A file the command will write: not a directory, in a folder that exists and can be written.
std::string file_out_problem(const std::string& flag, const std::string& out, int& code) {
  std::error_code ec;
  const fs::path p(out);
  code = kExitBadInput;
  if (fs::is_directory(p, ec)) return flag + " " + out + ": is a directory; give a file name";
  const std::string why = output_file_problem(p);
  return why.empty() ? "" : flag + " " + out + ": " + why;
}

// Without labels (before the clip is loaded) the sheet is as small as it can be: a first check.
media::ContactSheetLayout sheet_layout(const MediaRequest& r, const std::vector<std::string>& labels) {
  const VkExtent2D e = parse_size(r.scene.size);
  return media::contact_sheet_layout(
      e.width, e.height, labels.empty() ? std::vector<std::string>(frame_count(r)) : labels, r.columns);
}

// What media::video_settings_problem found, in the options' words; "" when there is nothing.
std::string video_problem(const media::VideoSettings& s, std::size_t frames) {
  const std::string size = std::to_string(s.width) + "x" + std::to_string(s.height);
  switch (media::video_settings_problem(s, frames)) {
    case media::VideoProblem::kNone:
      return "";
    case media::VideoProblem::kOddSize:
      return std::string(media::codec_label(s.format)) +
             " is written as yuv420p (what browsers play), which needs an even width and height; --size " +
             size + " is odd, give e.g. --size " + std::to_string(s.width + s.width % 2) + "x" +
             std::to_string(s.height + s.height % 2);
    case media::VideoProblem::kGifClipTooLarge:
      return "a GIF's palette is built from the whole clip, held in memory: " + std::to_string(frames) +
             " frames of " + size + " need " +
             std::to_string(std::llround(media::gif_clip_bytes(s, frames) / (1 << 20))) + " MiB, over the " +
             std::to_string(media::kGifMaxClipBytes >> 20) +
             " MiB limit; use a smaller --size, a larger STEP, or .mp4/.webm";
  }
  return "";
}

// "" when the sheet fits media's limits, else why and which option helps.
std::string contact_sheet_problem(const media::ContactSheetLayout& l) {
  if (media::contact_sheet_fits(l)) return "";
  return "a contact sheet of " + std::to_string(l.count) + " frames in " + std::to_string(l.columns) +
         " columns would be " + std::to_string(l.width) + "x" + std::to_string(l.height) +
         " px, over the limit of " + std::to_string(media::kContactSheetMaxSide) + " px a side and " +
         std::to_string(media::kContactSheetMaxPixels >> 20) +
         " megapixels; use a larger STEP, a smaller --size or another --columns";
}

bool has_png_extension(const fs::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".png";
}

// The scene and one animation time per frame of the range (frame i of the range is times[i]).
struct Prepared {
  SceneAssets assets;
  std::vector<float> times;
};

Prepared prepare(const MediaRequest& r) {
  Prepared p{load_scene_assets(r.scene), {}};
  require_skin_to_compare(r.compare_skin, scene_model(r.scene), p.assets.skin != nullptr);
  const anim::Clip& clip = p.assets.clip;
  for (long long f = r.start; f < r.end; f += r.step)
    p.times.push_back(anim::fixed_step_time(f, 1.0 / r.fps, clip.start_time(), clip.end_time(), clip.loop()));
  return p;
}

// Renders the frames into `sink`, then calls summary(seconds); returns run_with_gpu's exit code.
int render_shots(const MediaRequest& r, Prepared& p, media::FrameSink& sink,
                 const std::function<void(double)>& summary) {
  return run_with_gpu(r.gpu, [&](gpu::Context& ctx) {
    const render::RendererOptions ro = renderer_options(r.scene);
    render::Renderer renderer(ctx, std::move(p.assets.scene), p.assets.textures, ro);
    if (renderer.samples() != ro.msaa)
      std::fprintf(stderr, "note: --msaa %u is not supported by this device; using %d\n", ro.msaa,
                   static_cast<int>(renderer.samples()));
    const render::CaptureStats stats =
        render::capture(ctx, renderer, p.assets.clip, p.times, sink,
                        {.on_frame = r.progress_bar ? progress_bar() : r.on_frame,
                         .compare = r.compare,
                         .palette = palette_source(p.assets),
                         .skin = p.assets.skin_mode,
                         .compare_skin = compare_skin_cells(r.compare_skin)});
    summary(stats.seconds);
    return static_cast<int>(kExitOk);
  });
}

}  // namespace

std::function<void(std::size_t, std::size_t)> progress_bar() {
  return [](std::size_t done, std::size_t total) {
    constexpr int kWidth = 30;
    const int filled = total ? static_cast<int>(kWidth * done / total) : kWidth;
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r[%s] %zu/%zu frames", bar, done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  };
}

std::string video_request_problem(const MediaRequest& r, int& code) {
  if (std::string why = file_out_problem("--out", r.out, code); !why.empty()) return why;
  code = kExitUsage;
  const std::string why = video_problem(video_settings(r), frame_count(r));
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
  const std::string why = contact_sheet_problem(sheet_layout(r, {}));
  return why.empty() ? "" : "--contact-sheet " + r.out + ": " + why;
}

int render_video(const MediaRequest& r) {
  const media::VideoSettings s = video_settings(r);
  if (media::playback_fps(s) < double(s.rate_num) / s.rate_den)
    std::fprintf(stderr,
                 "note: GIF frame delays are whole hundredths of a second and browsers slow delays under 2 "
                 "down, so this GIF plays at 50 fps\n");
  Prepared p = prepare(r);
  media::VideoFileSink sink(r.out, s);
  return render_shots(r, p, sink, [&](double seconds) {
    const double kib = double(sink.bytes_written()) / 1024.0;
    char size[32];
    std::snprintf(size, sizeof size, kib < 1024 ? "%.0f KiB" : "%.1f MiB", kib < 1024 ? kib : kib / 1024.0);
    std::fprintf(stderr, "wrote %zu frames (%ux%u, %s, %s fps) to %s (%s) in %.1f s\n", p.times.size(),
                 s.width, s.height, media::codec_label(s.format),
                 base::significant(media::playback_fps(s), base::kMessageDigits).c_str(), r.out.c_str(), size,
                 seconds);
  });
}

int render_contact_sheet(const MediaRequest& r) {
  Prepared p = prepare(r);
  std::vector<std::string> labels;
  for (const float t : p.times) labels.push_back(media::time_label(t));
  const media::ContactSheetLayout l = sheet_layout(r, labels);
  if (const std::string why = contact_sheet_problem(l); !why.empty()) {
    std::fprintf(stderr, "quatskull render: --contact-sheet %s: %s\n", r.out.c_str(), why.c_str());
    return kExitUsage;
  }
  media::ContactSheetSink sink(r.out, l, labels);
  return render_shots(r, p, sink, [&](double seconds) {
    std::fprintf(stderr, "wrote a contact sheet of %zu frames (%d x %d, %llux%llu px) to %s in %.1f s\n",
                 l.count, l.columns, l.rows, static_cast<unsigned long long>(l.width),
                 static_cast<unsigned long long>(l.height), r.out.c_str(), seconds);
  });
}

}  // namespace qs::app
