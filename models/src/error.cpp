#include "graspkit/models/error.hpp"

namespace graspkit {

std::string FormatLocation(const std::string& file, std::size_t line, std::size_t column,
                           const std::string& field, const std::string& message) {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) {
    out += ":" + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  out += ": ";
  if (!field.empty()) out += field + ": ";
  out += message;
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
