#include "base/json_write.h"

#include "base/format_number.h"

namespace qs::base::json {

namespace {

template <class Fields>
std::string fields_text(const Fields& fields, Layout layout) {
  const char* sep = layout == Layout::Spaced ? ", " : ",";
  const char* colon = layout == Layout::Spaced ? ": " : ":";
  std::string out = "{";
  for (const Field& f : fields) {
    if (out.size() > 1) out += sep;
    out += str(f.first);
    out += colon;
    out += f.second;
  }
  return out + "}";
}

}  // namespace

std::string str(std::string_view s) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "\"";
  for (const char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {  // control characters must be escaped; other bytes pass as UTF-8
      out += "\\u00";
      out += kHex[c >> 4];
      out += kHex[c & 0xF];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string num(double v) {
  return significant(v, kFloatDigits);
}

std::string num(std::uint64_t v) {
  return std::to_string(v);
}

const char* boolean(bool b) {
  return b ? "true" : "false";
}

std::string object(std::initializer_list<Field> fields, Layout layout) {
  return fields_text(fields, layout);
}

std::string object(const std::vector<Field>& fields, Layout layout) {
  return fields_text(fields, layout);
}

std::string document(const std::vector<Field>& fields) {
  std::string out = "{\n";
  for (const Field& f : fields) {
    if (out.size() > 2) out += ",\n";
    out += "  " + str(f.first) + ": " + f.second;
  }
  return out + "\n}\n";
}

std::string numbers(std::initializer_list<float> values, Layout layout) {
  return array(
      values, [](float v) { return num(v); }, layout);
}

}  // namespace qs::base::json
