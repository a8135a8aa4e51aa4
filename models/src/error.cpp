#include "graspkit/models/error.hpp"

#include <string_view>

namespace graspkit {

std::string FormatLocation(const std::string& file, std::size_t line, std::size_t column,
                           const std::string& field, const std::string& message) {
  // append() rather than operator+ chains: GCC 12 emits a false -Wrestrict on the latter.
  std::string out;
  out.reserve(file.size() + field.size() + message.size() + 32);
  out.append(file.empty() ? std::string_view("<input>") : std::string_view(file));
  if (line > 0) {
    out.append(":").append(std::to_string(line));
    if (column > 0) out.append(":").append(std::to_string(column));
  }
  out.append(": ");
  if (!field.empty()) out.append(field).append(": ");
  out.append(message);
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
