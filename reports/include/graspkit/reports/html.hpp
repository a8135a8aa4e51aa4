#pragma once
// One self-contained HTML page per run: inline CSS, no scripts, no network; figures are
// referenced by relative paths inside the results folder so the page opens from disk.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace graspkit::reports {

/// A table of strings (header + rows), e.g. a CSV read back for the page.
struct TextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Index of a column by name, or -1.
  int Column(const std::string& name) const;
};

/// Reads a CSV written by the toolkit (RFC 4180 quoting, CRLF tolerated) into strings.
/// Throws InputError naming the file and line for ragged rows or unterminated quotes.
/// (A string table is what the page needs; the numeric reader in analysis/ is for data.)
TextTable ReadCsvText(const std::filesystem::path& path);

std::string HtmlEscape(const std::string& s);

class HtmlPage {
 public:
  explicit HtmlPage(std::string title);
  HtmlPage& Heading(const std::string& text, int level = 2);
  HtmlPage& Paragraph(const std::string& text);
  /// Key/value list (inputs, versions, provenance).
  HtmlPage& KeyValues(const std::vector<std::pair<std::string, std::string>>& items);
  /// A table; `caption` is shown above it; cells equal to "" render empty.
  HtmlPage& Table(const TextTable& table, const std::string& caption, std::size_t max_rows = 0);
  /// A figure: `relative_png` is referenced from the page (relative to the page's folder); the
  /// SVG beside it (same stem) is linked.
  HtmlPage& Figure(const std::string& relative_png, const std::string& caption);
  HtmlPage& Raw(const std::string& html);
  std::string str() const;
  /// Writes the page atomically.
  void Write(const std::filesystem::path& path) const;
  /// Every relative file the page references (img src and a href), for checks.
  const std::vector<std::string>& references() const { return refs_; }

 private:
  std::string title_;
  std::string body_;
  std::vector<std::string> refs_;
};

}  // namespace graspkit::reports
