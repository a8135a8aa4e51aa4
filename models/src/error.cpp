#include "graspkit/models/error.hpp"

#include <string_view>

namespace graspkit {

namespace {

// The message stays one line whatever the input held: a control character from a file (a name
// with a line break, a NUL byte in a cell, which cut the printed message short) is written as
// an escape. Bytes from 0x80 up pass (UTF-8 text: "±", "σ").
void AppendPrintable(std::string& out, std::string_view s) {
  static const char* const kHex = "0123456789abcdef";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out.push_back(ch);
    } else if (c == '\n') {
      out.append("\\n");
    } else if (c == '\r') {
      out.append("\\r");
    } else if (c == '\t') {
      out.append("\\t");
    } else {
      out.append("\\x").push_back(kHex[c >> 4]);
      out.push_back(kHex[c & 15]);
    }
  }
}

}  // namespace

std::string FormatLocation(const std::string& file, std::size_t line, std::size_t column,
                           const std::string& field, const std::string& message) {
  // append() rather than operator+ chains: GCC 12 emits a false -Wrestrict on the latter.
  std::string out;
  out.reserve(file.size() + field.size() + message.size() + 32);
  AppendPrintable(out, file.empty() ? std::string_view("<input>") : std::string_view(file));
  if (line > 0) {
    out.append(":").append(std::to_string(line));
    if (column > 0) out.append(":").append(std::to_string(column));
  }
  out.append(": ");
  if (!field.empty()) {
    AppendPrintable(out, field);
    out.append(": ");
  }
  AppendPrintable(out, message);
  return out;
}

InputError::InputError(std::string file, std::size_t line, std::string field, std::string message,
                       std::size_t column)
    : std::runtime_error(FormatLocation(file, line, column, field, message)),
      file_(std::move(file)),
      line_(line),
      column_(column),
      field_(std::move(field)),
      message_(std::move(message)) {}

InputError::InputError(std::string file, std::string message)
    : InputError(std::move(file), 0, "", std::move(message)) {}

}  // namespace graspkit
