#include "app/core/window_report.h"

#include <cstdio>
#include <initializer_list>
#include <string_view>
#include <utility>

#include "base/atomic_file.h"

namespace qs::app {

namespace {

using Field = std::pair<const char*, std::string>;

std::string str(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {  // control characters must be escaped; other bytes pass as UTF-8
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string num(double v) {  // %.9g: a float time reads back exactly
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}
std::string num(std::uint64_t v) {
  return std::to_string(v);
}
const char* boolean(bool b) {
  return b ? "true" : "false";
}

std::string object(std::initializer_list<Field> fields) {
  std::string out = "{";
  for (const Field& f : fields) out += (out.size() > 1 ? ", " : "") + str(f.first) + ": " + f.second;
  return out + "}";
}

template <class T, class F>
std::string array(const std::vector<T>& items, F&& each) {
  std::string out = "[";
  for (const T& item : items) out += (out.size() > 1 ? ", " : "") + each(item);
  return out + "]";
}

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

}  // namespace

std::string to_json(const WindowReport& r) {
  const auto screenshot = [](const WindowReport::Screenshot& s) {
    return object({{"path", str(s.path)}, {"size", size(s.size)}, {"overlay", boolean(s.overlay)}});
  };
  const auto msaa = [](const WindowReport::MsaaChange& m) {
    return object(
        {{"requested", num(std::uint64_t{m.requested})}, {"samples", num(std::uint64_t{m.samples})}});
  };
  const Field fields[] = {
      {"complete", boolean(r.complete)},
      {"exit_code", r.exit_code ? std::to_string(*r.exit_code) : "null"},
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
      {"animation_time", num(r.animation_time)},
      {"final_size", size(r.final_size)},
  };
  std::string out = "{\n";
  for (const Field& f : fields)
    out += std::string(out.size() > 2 ? ",\n" : "") + "  " + str(f.first) + ": " + f.second;
  return out + "\n}\n";
}

void write_report(const std::filesystem::path& path, const WindowReport& r) {
  base::write_file_atomically(path, to_json(r), base::Sync::Fast);
}

}  // namespace qs::app
