#include "graspkit/reports/html.hpp"

#include <algorithm>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"
#include "graspkit/models/version.hpp"

namespace graspkit::reports {

int TextTable::Column(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

TextTable ReadCsvText(const std::filesystem::path& path) {
  const std::string data = ReadFile(path);
  TextTable t;
  std::vector<std::string> row;
  std::string cell;
  bool quoted = false, any = false;
  std::size_t line = 1, row_line = 1;
  std::size_t i = 0;
  if (data.size() >= 3 && data.compare(0, 3, "\xEF\xBB\xBF") == 0) i = 3;
  auto end_row = [&]() {
    row.push_back(cell);
    cell.clear();
    if (!(row.size() == 1 && row[0].empty())) {
      if (t.header.empty()) {
        t.header = row;
      } else {
        if (row.size() != t.header.size())
          throw InputError(path.string(), row_line, "", "row has " + std::to_string(row.size()) +
                                                            " cells, header has " + std::to_string(t.header.size()));
        t.rows.push_back(row);
      }
    }
    row.clear();
    row_line = line;
  };
  for (; i < data.size(); ++i) {
    const char c = data[i];
    any = true;
    if (quoted) {
      if (c == '"') {
        if (i + 1 < data.size() && data[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(cell);
      cell.clear();
    } else if (c == '\r') {
      // CRLF: the '\n' ends the row.
    } else if (c == '\n') {
      ++line;
      end_row();
    } else {
      cell += c;
    }
  }
  if (quoted) throw InputError(path.string(), row_line, "", "unterminated quoted cell");
  if (any && (!cell.empty() || !row.empty())) end_row();
  if (t.header.empty()) throw InputError(path.string(), "empty CSV file");
  return t;
}

std::string HtmlEscape(const std::string& s) {
  std::string o;
  o.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

HtmlPage::HtmlPage(std::string title) : title_(std::move(title)) {}

HtmlPage& HtmlPage::Heading(const std::string& text, int level) {
  const std::string l = std::to_string(std::clamp(level, 1, 4));
  body_ += "<h" + l + ">" + HtmlEscape(text) + "</h" + l + ">\n";
  return *this;
}

HtmlPage& HtmlPage::Paragraph(const std::string& text) {
  body_ += "<p>" + HtmlEscape(text) + "</p>\n";
  return *this;
}

HtmlPage& HtmlPage::KeyValues(const std::vector<std::pair<std::string, std::string>>& items) {
  body_ += "<table class=\"kv\">\n";
  for (const auto& [k, v] : items) body_ += "<tr><th>" + HtmlEscape(k) + "</th><td>" + HtmlEscape(v) + "</td></tr>\n";
  body_ += "</table>\n";
  return *this;
}

HtmlPage& HtmlPage::Table(const TextTable& table, const std::string& caption, std::size_t max_rows) {
  body_ += "<table class=\"data\">\n<caption>" + HtmlEscape(caption) + "</caption>\n<thead><tr>";
  for (const auto& h : table.header) body_ += "<th>" + HtmlEscape(h) + "</th>";
  body_ += "</tr></thead>\n<tbody>\n";
  const std::size_t n = max_rows ? std::min(max_rows, table.rows.size()) : table.rows.size();
  for (std::size_t r = 0; r < n; ++r) {
    body_ += "<tr>";
    for (const auto& c : table.rows[r]) body_ += "<td>" + HtmlEscape(c) + "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</tbody>\n</table>\n";
  if (n < table.rows.size())
    body_ += "<p class=\"note\">First " + std::to_string(n) + " of " + std::to_string(table.rows.size()) +
             " rows; the CSV has them all.</p>\n";
  return *this;
}

HtmlPage& HtmlPage::Figure(const std::string& relative_png, const std::string& caption) {
  std::string svg = relative_png;
  if (svg.size() > 4 && svg.compare(svg.size() - 4, 4, ".png") == 0) svg.replace(svg.size() - 4, 4, ".svg");
  body_ += "<figure><img src=\"" + HtmlEscape(relative_png) + "\" alt=\"" + HtmlEscape(caption) +
           "\"><figcaption>" + HtmlEscape(caption) + " (<a href=\"" + HtmlEscape(svg) + "\">SVG</a>)</figcaption></figure>\n";
  refs_.push_back(relative_png);
  refs_.push_back(svg);
  return *this;
}

HtmlPage& HtmlPage::Raw(const std::string& html) {
  body_ += html;
  return *this;
}

std::string HtmlPage::str() const {
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + HtmlEscape(title_) +
                  "</title>\n<style>\n"
                  "body{font-family:system-ui,-apple-system,'Segoe UI',sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}\n"
                  "h1{border-bottom:2px solid #0072b2}h2{margin-top:2em;border-bottom:1px solid #ccc}\n"
                  "table{border-collapse:collapse;margin:1em 0;font-size:0.9em}\n"
                  "th,td{border:1px solid #ccc;padding:3px 8px;text-align:right}th{background:#f0f4f8}\n"
                  "table.kv th,table.kv td{text-align:left}caption{font-weight:bold;text-align:left;padding:4px 0}\n"
                  "figure{margin:1.5em 0}figure img{max-width:100%;border:1px solid #ddd}\n"
                  "figcaption{font-size:0.9em;color:#555}.note{color:#777;font-size:0.85em}.fail{color:#b00}\n"
                  "</style>\n</head>\n<body>\n<h1>" +
                  HtmlEscape(title_) + "</h1>\n";
  s += body_;
  s += "<p class=\"note\">Written by " + HtmlEscape(ToolkitId()) + ".</p>\n</body>\n</html>\n";
  return s;
}

void HtmlPage::Write(const std::filesystem::path& path) const { WriteFileAtomic(path, str()); }

}  // namespace graspkit::reports
