#pragma once
// Option checks, so an out-of-range value is a usage error (exit 2) that names the option and the
// bounds as written. CLI11 2.1's own Range / NonNegativeNumber print a double bound with %f
// ("0.000000 to 0.010000", "0.000000 to 1797…" for no upper bound) and have no "0 or at least".
#include <CLI/CLI.hpp>
#include <string>

#include "graspkit/models/file_io.hpp"

namespace graspkit::cli {

/// The value is a number >= `min`.
inline CLI::Validator AtLeast(double min) {
  const std::string m = FormatNumber(min);
  return CLI::Validator(
      [min, m](std::string& input) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(input, v)) return "Value " + input + " is not a number";
        if (!(v >= min)) return "Value " + input + " is below " + m;
        return {};
      },
      "NUMBER >= " + m, "AtLeast");
}

/// The value is a number in [lo, hi].
inline CLI::Validator Within(double lo, double hi) {
  const std::string l = FormatNumber(lo), h = FormatNumber(hi);
  return CLI::Validator(
      [lo, hi, l, h](std::string& input) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(input, v)) return "Value " + input + " is not a number";
        if (!(v >= lo && v <= hi)) return "Value " + input + " not in [" + l + ", " + h + "]";
        return {};
      },
      "NUMBER in [" + l + ", " + h + "]", "Within");
}

/// The value is 0 (a documented "off" / "every step") or a number >= `min`.
inline CLI::Validator ZeroOrAtLeast(double min) {
  const std::string m = FormatNumber(min);
  return CLI::Validator(
      [min, m](std::string& input) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(input, v)) return "Value " + input + " is not a number";
        if (!(v == 0.0 || v >= min)) return "Value " + input + " is neither 0 nor at least " + m;
        return {};
      },
      "0 or >= " + m, "ZeroOrAtLeast");
}

}  // namespace graspkit::cli
