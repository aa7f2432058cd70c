#include "app/core/window_report.h"

#include <sys/resource.h>

#include "app/core/json_out.h"
#include "base/atomic_file.h"

namespace qs::app {

namespace {

using namespace json;

std::string size(const WindowReport::Size& s) {
  return object({{"width", num(std::uint64_t{s.width})}, {"height", num(std::uint64_t{s.height})}});
}

std::string error(const io::Diagnostic& d) {
  return object({{"file", str(d.file)},
                 {"line", std::to_string(d.line)},
                 {"column", std::to_string(d.column)},
                 {"path", str(d.path)},
                 {"message", str(d.message)}});
}

std::string reload(const WindowReport::Reload& r) {
  return object({{"frame", num(r.frame)},
                 {"animation_time", num(r.animation_time)},
                 {"keys", num(std::uint64_t{r.keys})},
                 {"errors", array(r.errors, error)}});
}

std::string times(const WindowReport::FrameTimes& t) {
  return object({{"frames", num(t.frames)}, {"median_ms", num(t.median_ms)}});
}

std::string undo(const WindowReport::Undo& u) {
  return object({{"depth", num(u.depth)}, {"undone", num(u.undone)}, {"redone", num(u.redone)}});
}

// "layout": {"cells": [[x, y, w, h], ...], "grid": [x, y, w, h], "panels": {"name": [x, y, w, h], ...}}
// (panels shown only).
std::string layout(const WindowReport& r) {
  const auto cell = [](const std::array<std::uint32_t, 4>& c) {
    return array(c, [](std::uint32_t v) { return num(std::uint64_t{v}); });
  };
  std::vector<Field> panels;
  if (r.panels_shown)
    for (const WindowReport::Panel& p : r.panels)
      panels.emplace_back(p.name.c_str(),
                          array(std::array{p.x, p.y, p.width, p.height}, [](double v) { return num(v); }));
  return object(
      {{"cells", array(r.layout_cells, cell)}, {"grid", cell(r.layout_grid)}, {"panels", object(panels)}});
}

std::string clip(const WindowReport::Clip& c) {
  return object({{"path", str(c.path)},
                 {"save_path", str(c.save_path)},
                 {"keys", num(c.keys)},
                 {"start", num(c.start)},
                 {"end", num(c.end)},
                 {"model", str(c.model)}});
}

std::string memory(const WindowReport& r) {
  return object({{"blocks", num(r.memory.blocks)},
                 {"dedicated_blocks", num(r.memory.dedicated_blocks)},
                 {"block_bytes", num(r.memory.block_bytes)},
                 {"allocations", num(r.memory.allocations)},
                 {"allocated_bytes", num(r.memory.allocated_bytes)}});
}

}  // namespace

void report_layout(WindowReport& r, const render::CellRect& grid_area, std::size_t count, bool panels_shown) {
  r.layout_cells.clear();
  r.layout_grid = {};
  r.panels_shown = panels_shown;
  if (grid_area.width == 0) return;
  r.layout_grid = {grid_area.x, grid_area.y, grid_area.width, grid_area.height};
  for (const render::CellRect& c : render::grid_layout(grid_area, count).cells)
    r.layout_cells.push_back({c.x, c.y, c.width, c.height});
}

void fill_idle(WindowReport& r, std::uint64_t skipped, std::chrono::steady_clock::time_point start) {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const auto seconds = [](const timeval& t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
  r.idle.frames_skipped = skipped;
  r.idle.cpu_seconds = seconds(u.ru_utime) + seconds(u.ru_stime);
  r.idle.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string to_json(const WindowReport& r) {
  const auto screenshot = [](const WindowReport::Screenshot& s) {
    return object({{"path", str(s.path)}, {"size", size(s.size)}, {"overlay", boolean(s.overlay)}});
  };
  const auto msaa = [](const WindowReport::MsaaChange& m) {
    return object(
        {{"requested", num(std::uint64_t{m.requested})}, {"samples", num(std::uint64_t{m.samples})}});
  };
  const auto panel = [](const WindowReport::Panel& p) {
    return object({{"name", str(p.name)},
                   {"x", num(p.x)},
                   {"y", num(p.y)},
                   {"width", num(p.width)},
                   {"height", num(p.height)}});
  };
  const std::vector<Field> fields = {
      {"complete", boolean(r.complete)},
      {"exit_code", r.exit_code ? std::to_string(*r.exit_code) : "null"},
      {"exit_reason", r.exit_reason.empty() ? "null" : str(r.exit_reason)},
      {"unsaved_edits", boolean(r.unsaved_edits)},
      {"prompts", num(r.prompts)},
      {"undo", undo(r.undo)},
      {"frames_presented", num(r.frames_presented)},
      {"swapchain_recreations", array(r.swapchain_recreations, size)},
      {"minimised", boolean(r.minimised)},
      {"minimised_waits", num(r.minimised_waits)},
      {"minimised_episodes", array(r.minimised_episodes, [](std::uint64_t n) { return num(n); })},
      {"reloads", array(r.reloads, reload)},
      {"rejections", array(r.rejections, reload)},
      {"screenshots", array(r.screenshots, screenshot)},
      {"msaa_changes", array(r.msaa_changes, msaa)},
      {"validation_messages", r.validation_messages ? num(std::uint64_t{*r.validation_messages}) : "null"},
      {"memory", memory(r)},
      {"animation_time", num(r.animation_time)},
      {"final_size", size(r.final_size)},
      {"static_cache", boolean(r.static_cache)},
      {"interactive", boolean(r.interactive)},
      {"frame_time", times(r.frame_time)},
      {"frame_time_still_camera", times(r.frame_time_still)},
      {"frame_time_moving_camera", times(r.frame_time_moving)},
      {"scene_frames", object({{"cached", num(r.scene_frames.cached)},
                               {"static_redrawn", num(r.scene_frames.redrawn)},
                               {"direct", num(r.scene_frames.direct)},
                               {"trilinear", num(r.scene_frames.trilinear)}})},
      {"idle", object({{"frames_skipped", num(r.idle.frames_skipped)},
                       {"cpu_seconds", num(r.idle.cpu_seconds)},
                       {"wall_seconds", num(r.idle.wall_seconds)},
                       {"first_frame_cpu_seconds", num(r.idle.first_frame_cpu_seconds)},
                       {"first_frame_wall_seconds", num(r.idle.first_frame_wall_seconds)}})},
      {"compare", object({{"methods", array(r.compare_methods, [](const std::string& m) { return str(m); })},
                          {"cells", num(r.compare_cells)}})},
      {"overlay", object({{"viewport", size(r.overlay_viewport)}, {"panels", array(r.panels, panel)}})},
      {"layout", layout(r)},
      {"clip", clip(r.clip)},
  };
  return document(fields);
}

std::string report_fields_help() {
  return "complete (false while running), exit_code, exit_reason (quit, quit-after, closed, signal), "
         "unsaved_edits, prompts (unsaved-edits prompts shown), undo {depth, undone, redone}, "
         "frames_presented, swapchain_recreations, minimised, minimised_waits, minimised_episodes, reloads, "
         "rejections (each error with file:line:col), screenshots, msaa_changes, validation_messages, "
         "memory, animation_time, final_size, static_cache, interactive, frame_time, "
         "frame_time_still_camera, frame_time_moving_camera (median_ms), scene_frames, idle "
         "{frames_skipped, cpu_seconds, wall_seconds, ...}, compare {methods, cells}, overlay {viewport, "
         "panels}, layout {cells, grid, panels as [x, y, w, h]}, clip {path, save_path, keys, start, end}";
}

void write_report(const std::filesystem::path& path, const WindowReport& r) {
  base::write_file_atomically(path, to_json(r), base::Sync::Fast);
}

}  // namespace qs::app
