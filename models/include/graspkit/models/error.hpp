#pragma once
// The one exception type for bad user input (STYLE.md rule 7). Bugs of ours assert; anything the
// user handed us that is wrong throws InputError naming the file, the line (or frame), the field
// and what was expected. `what()` is the one-line message `file:line: field: message`.
#include <cstddef>
#include <stdexcept>
#include <string>

namespace graspkit {

class InputError : public std::runtime_error {
 public:
  /// line/column = 0 means "not applicable" and is left out of the message.
  InputError(std::string file, std::size_t line, std::string field, std::string message,
             std::size_t column = 0);
  InputError(std::string file, std::string message);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::size_t column() const { return column_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::size_t line_ = 0;
  std::size_t column_ = 0;
  std::string field_;
  std::string message_;
};

/// Formats `file:line:column: field: message`, dropping the parts that are empty / zero.
std::string FormatLocation(const std::string& file, std::size_t line, std::size_t column,
                           const std::string& field, const std::string& message);

}  // namespace graspkit
