#pragma once
// The strict, fast CSV reader behind every study data file (forces.csv, markers.csv, leds.csv).
//
// Dialect accepted (README "Study folders and `grasp validate`"):
//   - comma separated; a header row naming the columns, then one row per record;
//   - LF or CRLF line ends, an optional UTF-8 byte-order mark, header cells and text cells may be
//     double-quoted ("" escapes a quote), trailing blank lines are ignored;
//   - numbers as std::from_chars reads them (decimal or exponent form, no leading '+', no spaces).
// Rejected, naming file:line:column and the column: non-numeric or empty numeric cells, NaN/Inf,
// out-of-range numbers, missing or duplicate columns, ragged rows, blank lines inside the data,
// a line break inside a quoted cell, order violations (e.g. non-increasing time), an empty file,
// too few rows, a sample rate disagreeing with the expected one, a file over the size limit.
//
// Speed: the whole file is parsed in place in one pass (no per-line allocation, no copy of cells;
// only text cells become std::string). Rows map one-to-one onto lines: row r is on line r + 2,
// because blank lines inside the data and multi-line cells are refused.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace graspkit::analysis {

enum class CsvKind {
  kNumber,   ///< finite double
  kInteger,  ///< integer (stored exactly as double in `numbers`), |v| < 2^53
  kText,     ///< any cell (possibly quoted), stored in `texts`
};

enum class CsvOrder {
  kAny,
  kStrictlyIncreasing,  ///< e.g. the time column of forces.csv
  kNonDecreasing,       ///< e.g. frame in markers.csv (several rows per frame)
};

struct CsvColumn {
  std::string name;
  CsvKind kind = CsvKind::kNumber;
  CsvOrder order = CsvOrder::kAny;
  bool required = true;  ///< a missing optional column leaves its vector empty and present=false
  /// A number cell with |value| above this is refused at its line and column (a corrupt cell of
  /// 1e308 passed as finite and made inf further on).
  double max_abs = std::numeric_limits<double>::infinity();
};

struct CsvOptions {
  /// The columns wanted, each name at most once. Other columns in the file are skipped (FORMATS.md:
  /// columns may be added) but still count for the ragged-row check and must have unique names.
  std::vector<CsvColumn> columns;
  /// Files above this are refused before reading: 512 MiB is ~25 M force samples, far beyond
  /// any grasp trial (2000 rows ≈ 100 kB), yet small enough to never exhaust memory.
  std::size_t max_bytes = std::size_t{512} << 20;
  /// Fewer data rows than this is an error (forces need samples; a markers.csv may be empty).
  std::size_t min_rows = 1;
  /// More columns than this in the header is refused (defends the per-row column loop).
  std::size_t max_columns = 1024;
  /// Longest accepted text cell in bytes (marker and LED names are short).
  std::size_t max_text_bytes = 256;
  /// If set, the median spacing of `rate_column` (which must be strictly increasing) must give
  /// this rate within `rate_tolerance` (relative). The median ignores a few dropped samples.
  std::optional<double> rate_hz;
  std::string rate_column;
  double rate_tolerance = 0.01;
  /// Where the expected rate comes from, for the message (e.g. "study.yaml forces.rate_hz").
  std::string rate_source = "rate_hz";

  /// False (and a reason) for options that are a bug of the caller (duplicate names, …).
  bool IsValid(std::string* why) const;
};

struct CsvTable {
  std::string file;
  std::vector<std::string> header;  ///< every column of the file, in file order
  std::size_t rows = 0;
  /// Parallel to CsvOptions::columns: numbers[i] for number/integer columns, texts[i] for text.
  std::vector<std::vector<double>> numbers;
  std::vector<std::vector<std::string>> texts;
  std::vector<bool> present;
  /// 1-based file line of data row r (the header is line 1).
  static std::size_t LineOfRow(std::size_t r) { return r + 2; }
};

/// Parses CSV text already in memory; `file` names it in messages. Throws InputError.
CsvTable ParseCsv(std::string_view text, const std::string& file, const CsvOptions& options);
/// Reads (bounded by options.max_bytes) and parses a file. Throws InputError.
CsvTable ReadCsv(const std::filesystem::path& path, const CsvOptions& options);

}  // namespace graspkit::analysis
