#include "app/core/json_out.h"

#include <cstdio>

namespace qs::app::json {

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

std::string num(double v) {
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

std::string document(const std::vector<Field>& fields) {
  std::string out = "{\n";
  for (const Field& f : fields)
    out += std::string(out.size() > 2 ? ",\n" : "") + "  " + str(f.first) + ": " + f.second;
  return out + "\n}\n";
}

}  // namespace qs::app::json
