#include "graspkit/models/error.hpp"

namespace graspkit {

std::string FormatLocation(const std::string& file, std::size_t line, std::size_t column,
                           const std::string& field, const std::string& message) {
  // Built with append() rather than operator+ chains: GCC 12 at -O3 emits a false -Wrestrict
  // warning for `s += "x" + std::to_string(n)`.
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    out.append(1, ':').append(std::to_string(line));
    if (column > 0) out.append(1, ':').append(std::to_string(column));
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
