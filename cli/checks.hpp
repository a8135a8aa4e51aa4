#pragma once
// Option checks, so an out-of-range value is a usage error (exit 2) that names the option and the
// bounds as written. CLI11 2.1's own Range / NonNegativeNumber print a double bound with %f
// ("0.000000 to 0.010000", "0.000000 to 1797…" for no upper bound) and have no "0 or at least".
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/names.hpp"

namespace graspkit::cli {

/// A number check: `ok(v)` accepts the value; a refusal reads "Value <input> <refusal>". No option
/// here has a meaning for inf or nan (an `inf` output step would write only the header, an `inf`
/// cut-off no filter), so a non-finite value is refused before `ok` sees it.
template <class Ok>
CLI::Validator NumberCheck(std::string description, std::string name, Ok ok, std::string refusal) {
  return CLI::Validator(
      [ok, refusal](std::string& input) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(input, v)) return "Value " + input + " is not a number";
        if (!std::isfinite(v)) return "Value " + input + " is not a finite number";
        return ok(v) ? std::string() : "Value " + input + " " + refusal;
      },
      std::move(description), std::move(name));
}

/// The value is a number >= `min`.
inline CLI::Validator AtLeast(double min) {
  const std::string m = FormatNumber(min);
  return NumberCheck(
      "NUMBER >= " + m, "AtLeast", [min](double v) { return v >= min; }, "is below " + m);
}

/// The value is a number > `min`.
inline CLI::Validator Above(double min) {
  const std::string m = FormatNumber(min);
  return NumberCheck(
      "NUMBER > " + m, "Above", [min](double v) { return v > min; }, "is not above " + m);
}

/// The value is a number in [lo, hi].
inline CLI::Validator Within(double lo, double hi) {
  const std::string range = "[" + FormatNumber(lo) + ", " + FormatNumber(hi) + "]";
  return NumberCheck(
      "NUMBER in " + range, "Within", [lo, hi](double v) { return v >= lo && v <= hi; }, "not in " + range);
}

/// The value is an even whole number in [lo, hi] (a video frame size).
inline CLI::Validator EvenWithin(int lo, int hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return NumberCheck(
      "EVEN NUMBER in " + range, "EvenWithin",
      [lo, hi](double v) { return v >= lo && v <= hi && std::fmod(v, 2.0) == 0.0; },
      "is not an even number in " + range);
}

/// The value is 0 (a documented "off") or a number >= `min`.
inline CLI::Validator ZeroOrAtLeast(double min) {
  const std::string m = FormatNumber(min);
  return NumberCheck(
      "0 or >= " + m, "ZeroOrAtLeast", [min](double v) { return v == 0.0 || v >= min; },
      "is neither 0 nor at least " + m);
}

/// A choice among a library's name list (graspkit/models/names.hpp), so the CLI accepts exactly
/// what the parser behind it does: "--cost: zz not in {centering,illustrative,…}" (exit 2).
inline CLI::Validator OneOf(const NameList& names) { return CLI::IsMember(names); }

/// The names for an option's help text: "a | b | c".
inline std::string Choices(const NameList& names) { return JoinNames(names, " | "); }

/// An input file (`folder` false) or folder that must exist. A missing one is an input error (exit
/// 3), as every file a command reads is: "grasp: x.yaml: --model: file not found or not a regular
/// file". CLI11's ExistingFile made it a usage error (exit 2: "--model: File does not exist:
/// x.yaml") while validate, analyze and track said exit 3 for the same mistake. The check throws
/// InputError itself; CLI11 2.1 lets anything but its ValidationError pass out of parse().
inline CLI::Validator InputPath(const std::string& option, bool folder = false) {
  return CLI::Validator(
      [option, folder](std::string& input) -> std::string {
        std::error_code ec;
        const bool ok =
            folder ? std::filesystem::is_directory(input, ec) : std::filesystem::is_regular_file(input, ec);
        if (!ok)
          throw InputError(
              input, 0, option,
              folder ? (std::filesystem::exists(input, ec) ? "is not a folder" : "folder not found")
                     : (std::filesystem::is_directory(input, ec) ? "is a folder; expected a file"
                                                                 : "file not found or not a regular file"));
        return std::string();
      },
      folder ? "FOLDER" : "FILE", "InputPath");
}
inline CLI::Validator InputFile(const std::string& option) { return InputPath(option, false); }
inline CLI::Validator InputFolder(const std::string& option) { return InputPath(option, true); }

}  // namespace graspkit::cli
