#include "graspkit/analysis/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "graspkit/models/error.hpp"
#include "graspkit/models/file_io.hpp"

namespace graspkit::analysis {
namespace {

// Hand-written rather than a CSV library: none of the packaged ones (e.g. libcsv, rapidcsv) parse
// in place into columns with file:line:column errors for each rejection FORMATS.md demands, and
// std::from_chars (libstdc++ 12: the fast_float algorithm) already does the hard part, numbers.

constexpr double kMaxExactInteger = 9007199254740992.0;  // 2^53

bool IsLineEnd(char c) { return c == '\n' || c == '\r'; }
bool IsDelimiter(char c) { return c == ',' || c == '\n' || c == '\r'; }

// One planned column of the file: where its cells go.
struct Plan {
  int opt = -1;  // index into options.columns, -1 = skipped
  CsvKind kind = CsvKind::kText;
  CsvOrder order = CsvOrder::kAny;
  std::vector<double>* numbers = nullptr;
  std::vector<std::string>* texts = nullptr;
};

class Parser {
 public:
  Parser(std::string_view text, const std::string& file, const CsvOptions& o)
      : p_(text.data()), end_(text.data() + text.size()), file_(file), o_(o) {}

  CsvTable Run();

 private:
  [[noreturn]] void Fail(const char* at, const std::string& field, const std::string& msg) const {
    throw InputError(file_, line_, field, msg, static_cast<std::size_t>(at - line_start_) + 1);
  }
  // Text of the cell starting at `at` (up to the next delimiter, at most 40 bytes) for messages.
  std::string Snippet(const char* at) const {
    const char* e = at;
    while (e < end_ && !IsDelimiter(*e) && e - at < 40) ++e;
    return std::string(at, e);
  }
  const std::string& Name(std::size_t c) const { return header_[c]; }

  // Reads one cell (quoted or not) into `out` if non-null; leaves p_ on the delimiter.
  void ReadTextCell(std::size_t c, std::string* out);
  // A quoted number: the quotes are stripped and the inside must be exactly one number.
  void ReadNumberCell(std::size_t c, const Plan& plan);
  void ReadHeader();
  // Consumes a line end (LF, CRLF, or a final CR at the end of the buffer); true if one was there.
  bool EatLineEnd();
  bool RestIsBlank(const char* from) const;
  void CheckRate(CsvTable& t) const;

  const char* p_;
  const char* end_;
  const char* line_start_ = nullptr;
  std::size_t line_ = 1;
  const std::string& file_;
  const CsvOptions& o_;
  std::vector<std::string> header_;
};

bool Parser::EatLineEnd() {
  if (p_ >= end_) return true;
  if (*p_ == '\n') {
    ++p_;
    return true;
  }
  if (*p_ == '\r') {
    if (p_ + 1 == end_) {
      ++p_;
      return true;
    }
    if (p_[1] == '\n') {
      p_ += 2;
      return true;
    }
    Fail(p_, "", "carriage return not followed by a line feed (expected LF or CRLF line ends)");
  }
  return false;
}

bool Parser::RestIsBlank(const char* from) const {
  for (const char* q = from; q < end_; ++q)
    if (!IsLineEnd(*q) && *q != ' ' && *q != '\t') return false;
  return true;
}

void Parser::ReadTextCell(std::size_t c, std::string* out) {
  const std::string& field = c < header_.size() ? Name(c) : std::string();
  const char* start = p_;
  if (p_ < end_ && *p_ == '"') {
    ++p_;
    if (out) out->clear();
    for (;;) {
      const char* q = p_;
      while (q < end_ && *q != '"' && !IsLineEnd(*q)) ++q;
      if (q >= end_) Fail(start, field, "unterminated quoted cell");
      if (IsLineEnd(*q)) Fail(q, field, "line break inside a quoted cell (not supported; one record per line)");
      if (out) out->append(p_, q);
      if (q + 1 < end_ && q[1] == '"') {  // "" is an escaped quote
        if (out) out->push_back('"');
        p_ = q + 2;
        continue;
      }
      p_ = q + 1;
      break;
    }
    if (p_ < end_ && !IsDelimiter(*p_)) Fail(p_, field, "unexpected text after the closing quote");
  } else {
    const char* q = p_;
    while (q < end_ && !IsDelimiter(*q)) {
      if (*q == '"') Fail(q, field, "quote inside an unquoted cell (quote the whole cell and double the quote)");
      ++q;
    }
    if (out) out->assign(p_, q);
    p_ = q;
  }
  if (out && out->size() > o_.max_text_bytes)
    Fail(start, field, "text cell longer than " + std::to_string(o_.max_text_bytes) + " bytes");
}

void Parser::ReadHeader() {
  std::string cell;
  for (;;) {
    const char* start = p_;
    ReadTextCell(header_.size(), &cell);
    if (cell.empty()) Fail(start, "", "empty column name in the header (column " + std::to_string(header_.size() + 1) + ")");
    for (std::size_t j = 0; j < header_.size(); ++j)
      if (header_[j] == cell)
        Fail(start, cell, "duplicate column (also column " + std::to_string(j + 1) + "); column names must be unique");
    header_.push_back(cell);
    if (header_.size() > o_.max_columns)
      Fail(start, "", "more than " + std::to_string(o_.max_columns) + " columns in the header");
    if (p_ < end_ && *p_ == ',') {
      ++p_;
      continue;
    }
    EatLineEnd();
    break;
  }
  ++line_;
  line_start_ = p_;
}

void Parser::ReadNumberCell(std::size_t c, const Plan& plan) {
  const char* start = p_;
  const char* num_begin = p_;
  const char* num_end = end_;
  const bool quoted = p_ < end_ && *p_ == '"';
  if (quoted) {
    num_begin = p_ + 1;
    num_end = num_begin;
    while (num_end < end_ && *num_end != '"' && !IsLineEnd(*num_end)) ++num_end;
    if (num_end >= end_ || *num_end != '"') Fail(start, Name(c), "unterminated quoted cell");
  }
  double v = 0;
  const char* after = nullptr;
  if (plan.kind == CsvKind::kInteger) {
    long long iv = 0;
    auto r = std::from_chars(num_begin, num_end, iv);
    if (r.ec == std::errc::result_out_of_range) Fail(start, Name(c), "integer out of range: '" + Snippet(start) + "'");
    if (r.ec != std::errc() || r.ptr == num_begin) {
      if (num_begin == num_end || IsDelimiter(*num_begin)) Fail(start, Name(c), "empty cell; expected an integer");
      Fail(start, Name(c), "expected an integer, got '" + Snippet(start) + "'");
    }
    v = static_cast<double>(iv);
    if (std::fabs(v) >= kMaxExactInteger) Fail(start, Name(c), "integer out of range: '" + Snippet(start) + "'");
    after = r.ptr;
  } else {
    auto r = std::from_chars(num_begin, num_end, v);
    if (r.ec == std::errc::result_out_of_range) Fail(start, Name(c), "number out of range: '" + Snippet(start) + "'");
    if (r.ec != std::errc() || r.ptr == num_begin) {
      if (num_begin == num_end || IsDelimiter(*num_begin)) Fail(start, Name(c), "empty cell; expected a number");
      Fail(start, Name(c), "expected a number, got '" + Snippet(start) + "'");
    }
    after = r.ptr;
  }
  if (quoted) {
    if (after != num_end) Fail(start, Name(c), (plan.kind == CsvKind::kInteger ? "expected an integer, got '" : "expected a number, got '") + Snippet(start) + "'");
    after = num_end + 1;
  }
  if (after < end_ && !IsDelimiter(*after))
    Fail(start, Name(c), (plan.kind == CsvKind::kInteger ? "expected an integer, got '" : "expected a number, got '") + Snippet(start) + "'");
  if (!std::isfinite(v)) Fail(start, Name(c), "NaN and infinity are not allowed; expected a finite number");
  std::vector<double>& col = *plan.numbers;
  if (plan.order != CsvOrder::kAny && !col.empty()) {
    const double prev = col.back();
    if (plan.order == CsvOrder::kStrictlyIncreasing && !(v > prev))
      Fail(start, Name(c), "must be strictly increasing: " + Snippet(start) + " follows " + FormatNumber(prev) + " on line " + std::to_string(line_ - 1));
    if (plan.order == CsvOrder::kNonDecreasing && v < prev)
      Fail(start, Name(c), "must not decrease: " + Snippet(start) + " follows " + FormatNumber(prev) + " on line " + std::to_string(line_ - 1));
  }
  col.push_back(v);
  p_ = after;
}

void Parser::CheckRate(CsvTable& t) const {
  if (!o_.rate_hz || t.rows < 2) return;
  std::size_t k = 0;
  while (k < o_.columns.size() && o_.columns[k].name != o_.rate_column) ++k;
  if (k == o_.columns.size() || !t.present[k]) return;
  const std::vector<double>& x = t.numbers[k];
  std::vector<double> dt(x.size() - 1);
  for (std::size_t i = 1; i < x.size(); ++i) dt[i - 1] = x[i] - x[i - 1];
  std::vector<double> sorted = dt;
  const auto mid = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  const double rate = 1.0 / *mid;
  const double want = *o_.rate_hz;
  if (std::fabs(rate / want - 1.0) <= o_.rate_tolerance) return;
  // Point at the first sample whose spacing disagrees, so the user can look there.
  std::size_t first = 0;
  while (first < dt.size() && std::fabs(1.0 / (dt[first] * want) - 1.0) <= o_.rate_tolerance) ++first;
  if (first == dt.size()) first = 0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "sample rate is %.6g Hz (median spacing %.6g s); %s is %.6g Hz (more than %.3g %% apart)",
                rate, *mid, o_.rate_source.c_str(), want, o_.rate_tolerance * 100.0);
  throw InputError(file_, CsvTable::LineOfRow(first + 1), o_.rate_column, buf);
}

CsvTable Parser::Run() {
  CsvTable t;
  t.file = file_;
  const std::size_t nopt = o_.columns.size();
  t.numbers.resize(nopt);
  t.texts.resize(nopt);
  t.present.assign(nopt, false);

  if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;
  line_start_ = p_;
  if (RestIsBlank(p_)) throw InputError(file_, 1, "", "empty file; expected a header row naming the columns", 1);

  ReadHeader();
  t.header = header_;
  const std::size_t ncols = header_.size();

  std::vector<Plan> plan(ncols);
  for (std::size_t k = 0; k < nopt; ++k) {
    const CsvColumn& want = o_.columns[k];
    const auto it = std::find(header_.begin(), header_.end(), want.name);
    if (it == header_.end()) {
      if (!want.required) continue;
      std::string have;
      for (const auto& h : header_) have += (have.empty() ? "" : ", ") + h;
      throw InputError(file_, 1, want.name, "missing column; the header has: " + have);
    }
    Plan& pl = plan[static_cast<std::size_t>(it - header_.begin())];
    pl.opt = static_cast<int>(k);
    pl.kind = want.kind;
    pl.order = want.order;
    pl.numbers = &t.numbers[k];
    pl.texts = &t.texts[k];
    t.present[k] = true;
  }

  // One reservation up front instead of repeated growth (line count ≈ row count).
  std::size_t est = 0;
  for (const char* q = p_; q < end_;) {
    const void* nl = std::memchr(q, '\n', static_cast<std::size_t>(end_ - q));
    ++est;
    if (!nl) break;
    q = static_cast<const char*>(nl) + 1;
  }
  for (std::size_t c = 0; c < ncols; ++c) {
    if (plan[c].opt < 0) continue;
    if (plan[c].kind == CsvKind::kText) plan[c].texts->reserve(est);
    else plan[c].numbers->reserve(est);
  }

  std::string scratch;
  while (p_ < end_) {
    line_start_ = p_;
    if (IsLineEnd(*p_)) {  // a blank line: fine only if nothing but blank lines follow
      if (RestIsBlank(p_)) break;
      Fail(p_, "", "blank line inside the data (only trailing blank lines are allowed)");
    }
    for (std::size_t c = 0; c < ncols; ++c) {
      if (c > 0) {
        if (p_ >= end_ || *p_ != ',')
          Fail(p_, "", "row has " + std::to_string(c) + " cells; the header has " + std::to_string(ncols));
        ++p_;
      }
      const Plan& pl = plan[c];
      if (pl.opt < 0) ReadTextCell(c, nullptr);
      else if (pl.kind == CsvKind::kText) {
        ReadTextCell(c, &scratch);
        pl.texts->push_back(scratch);
      } else ReadNumberCell(c, pl);
    }
    if (p_ < end_ && *p_ == ',')
      Fail(p_, "", "row has more cells than the header's " + std::to_string(ncols));
    EatLineEnd();
    ++t.rows;
    ++line_;
  }
  if (t.rows < o_.min_rows)
    throw InputError(file_, CsvTable::LineOfRow(t.rows), "",
                     "file has " + std::to_string(t.rows) + " data rows; expected at least " + std::to_string(o_.min_rows));
  CheckRate(t);
  return t;
}

}  // namespace

bool CsvOptions::IsValid(std::string* why) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name.empty()) {
      if (why) *why = "empty column name requested";
      return false;
    }
    for (std::size_t j = 0; j < i; ++j)
      if (columns[i].name == columns[j].name) {
        if (why) *why = "column '" + columns[i].name + "' requested twice";
        return false;
      }
    if (columns[i].kind == CsvKind::kText && columns[i].order != CsvOrder::kAny) {
      if (why) *why = "text column '" + columns[i].name + "' cannot have an order";
      return false;
    }
  }
  if (rate_hz) {
    const auto it = std::find_if(columns.begin(), columns.end(), [&](const CsvColumn& c) { return c.name == rate_column; });
    if (!(*rate_hz > 0) || it == columns.end() || it->order != CsvOrder::kStrictlyIncreasing) {
      if (why) *why = "rate_hz needs a positive rate and a strictly increasing rate_column";
      return false;
    }
  }
  return true;
}

CsvTable ParseCsv(std::string_view text, const std::string& file, const CsvOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("ParseCsv: " + why);
  if (text.size() > options.max_bytes)
    throw InputError(file, "file is " + std::to_string(text.size()) + " bytes, over the limit of " +
                               std::to_string(options.max_bytes) + " bytes");
  return Parser(text, file, options).Run();
}

CsvTable ReadCsv(const std::filesystem::path& path, const CsvOptions& options) {
  const std::string data = ReadFile(path, options.max_bytes);
  return ParseCsv(data, path.string(), options);
}

}  // namespace graspkit::analysis
