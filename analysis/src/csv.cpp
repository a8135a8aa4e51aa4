#include "graspkit/analysis/csv.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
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

// Page faults dominate a one-pass parser on fresh memory (on the 2-core VM here a 4 KiB fault
// costs ~10 µs, as much as parsing 2 kB): large buffers are prefaulted with one madvise call
// (MADV_POPULATE_WRITE, Linux >= 5.14). Failure is harmless: the pages then fault one by one.
void Prefault(void* p, std::size_t bytes) {
#ifdef MADV_POPULATE_WRITE
  if (bytes < (std::size_t{1} << 20)) return;
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
  if (e > b) ::madvise(reinterpret_cast<void*>(b), e - b, MADV_POPULATE_WRITE);
#else
  (void)p;
  (void)bytes;
#endif
}

bool IsLineEnd(char c) { return c == '\n' || c == '\r'; }
bool IsDelimiter(char c) { return c == ',' || c == '\n' || c == '\r'; }

// One planned column of the file: where its cells go.
struct Plan {
  int opt = -1;  // index into options.columns, -1 = skipped
  CsvKind kind = CsvKind::kText;
  CsvOrder order = CsvOrder::kAny;
  double max_abs = std::numeric_limits<double>::infinity();
  std::vector<double>* numbers = nullptr;
  std::vector<std::string>* texts = nullptr;
};

class Parser {
 public:
  Parser(const std::string& file, const CsvOptions& o) : file_(file), o_(o) {}

  // The parser works on a window of complete lines (the whole text, or one chunk of a file being
  // streamed): no line ever spans two windows, so cells never do either.
  void SetWindow(const char* begin, const char* end) {
    p_ = begin;
    end_ = end;
  }
  // BOM, header, column plan, reservations. `total_bytes` sizes the reservations; `at_eof` says
  // whether the window is the rest of the file (to tell an empty file from a blank first line).
  void Start(std::size_t total_bytes, bool at_eof);
  void Rows();    // every row of the window
  CsvTable Finish();
  const char* position() const { return p_; }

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

  const char* p_ = nullptr;
  const char* end_ = nullptr;
  std::size_t blank_line_ = 0;  // first blank line seen (an error if a row follows)
  CsvTable t_;
  std::vector<Plan> plan_;
  std::string scratch_;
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
  if (!(std::fabs(v) <= plan.max_abs))
    Fail(start, Name(c),
         "|value| above " + FormatNumber(plan.max_abs) + ", no recording holds that: '" + Snippet(start) +
             "'");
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
  // The median of at most 4097 evenly spread spacings: as robust to dropouts as the full median,
  // without a second column-sized allocation.
  const std::size_t stride = std::max<std::size_t>(1, (x.size() - 1) / 4096);
  std::vector<double> dt;
  dt.reserve((x.size() - 1) / stride + 1);
  for (std::size_t i = 1; i < x.size(); i += stride) dt.push_back(x[i] - x[i - 1]);
  const auto mid = dt.begin() + static_cast<std::ptrdiff_t>(dt.size() / 2);
  std::nth_element(dt.begin(), mid, dt.end());
  const double median = *mid;
  const double rate = 1.0 / median;
  const double want = *o_.rate_hz;
  if (std::fabs(rate / want - 1.0) <= o_.rate_tolerance) return;
  // Point at the first sample whose spacing disagrees, so the user can look there.
  std::size_t first = 0;
  while (first + 1 < x.size() && std::fabs(1.0 / ((x[first + 1] - x[first]) * want) - 1.0) <= o_.rate_tolerance) ++first;
  if (first + 1 == x.size()) first = 0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "sample rate is %.6g Hz (median spacing %.6g s); %s is %.6g Hz (more than %.3g %% apart)",
                rate, median, o_.rate_source.c_str(), want, o_.rate_tolerance * 100.0);
  throw InputError(file_, CsvTable::LineOfRow(first + 1), o_.rate_column, buf);
}

void Parser::Start(std::size_t total_bytes, bool at_eof) {
  CsvTable& t = t_;
  t.file = file_;
  const std::size_t nopt = o_.columns.size();
  t.numbers.resize(nopt);
  t.texts.resize(nopt);
  t.present.assign(nopt, false);

  if (end_ - p_ >= 3 && std::memcmp(p_, "\xEF\xBB\xBF", 3) == 0) p_ += 3;
  line_start_ = p_;
  // Empty: nothing but blank lines (known when the window is the rest of the file). Otherwise
  // the header must be line 1.
  if (at_eof && RestIsBlank(p_)) throw InputError(file_, 1, "", "empty file; expected a header row naming the columns", 1);
  {
    const char* q = p_;
    while (q < end_ && (*q == ' ' || *q == '\t' || *q == '\r')) ++q;
    if (q == end_ || *q == '\n') throw InputError(file_, 1, "", "line 1 is blank; expected a header row naming the columns", 1);
  }

  ReadHeader();
  t.header = header_;
  const std::size_t ncols = header_.size();

  plan_.assign(ncols, Plan{});
  for (std::size_t k = 0; k < nopt; ++k) {
    const CsvColumn& want = o_.columns[k];
    const auto it = std::find(header_.begin(), header_.end(), want.name);
    if (it == header_.end()) {
      if (!want.required) continue;
      std::string have;
      for (const auto& h : header_) have += (have.empty() ? "" : ", ") + h;
      throw InputError(file_, 1, want.name,
                       "missing column; the header has: " + have + SeparatorHint(header_));
    }
    Plan& pl = plan_[static_cast<std::size_t>(it - header_.begin())];
    pl.opt = static_cast<int>(k);
    pl.kind = want.kind;
    pl.order = want.order;
    pl.max_abs = want.max_abs;
    pl.numbers = &t.numbers[k];
    pl.texts = &t.texts[k];
    t.present[k] = true;
  }

  // One reservation up front instead of repeated growth, estimated from the first lines' mean
  // length (+25 %): counting every newline would be an extra pass over memory, which costs as
  // much as the parse. Vectors still grow if the estimate is short.
  std::size_t est = 16;
  {
    const char* q = p_;
    std::size_t lines = 0;
    while (q < end_ && lines < 64) {
      const void* nl = std::memchr(q, '\n', static_cast<std::size_t>(end_ - q));
      q = nl ? static_cast<const char*>(nl) + 1 : end_;
      ++lines;
    }
    if (q > p_) {
      const double per_line = static_cast<double>(q - p_) / static_cast<double>(lines);
      est += static_cast<std::size_t>(1.25 * static_cast<double>(total_bytes) / per_line);
    }
    // Capped (8 Mi rows, 64 MiB per column): a few short rows followed by megabytes of trailing
    // blank lines must not reserve gigabytes; longer files simply grow past it.
    est = std::min<std::size_t>(est, std::size_t{1} << 23);
  }
  for (std::size_t c = 0; c < ncols; ++c) {
    if (plan_[c].opt < 0) continue;
    if (plan_[c].kind == CsvKind::kText) {
      plan_[c].texts->reserve(est);
    } else {
      plan_[c].numbers->reserve(est);
      Prefault(plan_[c].numbers->data(), est * sizeof(double));
    }
  }
}

void Parser::Rows() {
  const std::size_t ncols = plan_.size();
  while (p_ < end_) {
    line_start_ = p_;
    if (*p_ == ' ' || *p_ == '\t') {  // spaces or tabs alone on a line make it blank too
      const char* q = p_;
      while (q < end_ && (*q == ' ' || *q == '\t')) ++q;
      if (q == end_ || IsLineEnd(*q)) p_ = q;
    }
    if (p_ == end_ || IsLineEnd(*p_)) {  // a blank line: fine only if nothing but blank lines follow
      if (!blank_line_) blank_line_ = line_;
      EatLineEnd();
      ++line_;
      continue;
    }
    if (blank_line_)
      throw InputError(file_, blank_line_, "", "blank line inside the data (only trailing blank lines are allowed)", 1);
    for (std::size_t c = 0; c < ncols; ++c) {
      if (c > 0) {
        if (p_ >= end_ || *p_ != ',')
          Fail(p_, "", "row has " + std::to_string(c) + " cells; the header has " + std::to_string(ncols));
        ++p_;
      }
      const Plan& pl = plan_[c];
      if (pl.opt < 0) {
        ReadTextCell(c, nullptr);
      } else if (pl.kind == CsvKind::kText) {
        ReadTextCell(c, &scratch_);
        pl.texts->push_back(scratch_);
      } else {
        ReadNumberCell(c, pl);
      }
    }
    if (p_ < end_ && *p_ == ',') Fail(p_, "", "row has more cells than the header's " + std::to_string(ncols));
    EatLineEnd();
    ++t_.rows;
    ++line_;
  }
}

CsvTable Parser::Finish() {
  CsvTable& t = t_;
  if (t.rows < o_.min_rows)
    throw InputError(file_, CsvTable::LineOfRow(t.rows), "",
                     "file has " + std::to_string(t.rows) + (t.rows == 1 ? " data row" : " data rows") +
                         "; expected at least " + std::to_string(o_.min_rows));
  CheckRate(t);
  return std::move(t_);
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
  Parser parser(file, options);
  parser.SetWindow(text.data(), text.data() + text.size());
  parser.Start(text.size(), true);
  parser.Rows();
  return parser.Finish();
}

CsvTable ReadCsv(const std::filesystem::path& path, const CsvOptions& options) {
  // Streamed in chunks of whole lines through one small buffer, each parsed while it is still in
  // cache: reading the whole file first (ReadFile) costs a zero-fill, a copy and a cold pass over
  // memory, more than the parse itself on the machine this was tuned on, and holds the file twice.
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("ReadCsv: " + why);
  const std::string name = path.string();
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return ParseCsv(ReadFile(path, options.max_bytes), name, options);  // ReadFile words the error
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) throw InputError(name, "file not found or not a regular file");
  const auto size = static_cast<std::size_t>(st.st_size);
  auto too_large = [&](std::size_t n) {
    return InputError(name, "file is " + std::to_string(n) + " bytes, over the limit of " +
                                std::to_string(options.max_bytes) + " bytes");
  };
  if (size > options.max_bytes) throw too_large(size);

  constexpr std::size_t kChunk = std::size_t{256} << 10;  // fits in L2 with the columns' write streams
  std::unique_ptr<char[]> buf;
  std::size_t cap = 0, have = 0, total = 0;
  bool eof = false, started = false;
  Parser parser(name, options);
  while (!eof) {
    if (cap < have + kChunk) {  // grows only for a line longer than a chunk
      const std::size_t ncap = std::max(have + kChunk, 2 * cap);
      std::unique_ptr<char[]> nbuf(new char[ncap]);
      if (have) std::memcpy(nbuf.get(), buf.get(), have);
      buf = std::move(nbuf);
      cap = ncap;
    }
    const ssize_t r = ::read(fd, buf.get() + have, cap - have);
    if (r < 0) {
      if (errno == EINTR) continue;
      throw InputError(name, std::string("read error: ") + std::strerror(errno));
    }
    if (r == 0) eof = true;
    have += static_cast<std::size_t>(r);
    total += static_cast<std::size_t>(r);
    if (total > options.max_bytes) throw too_large(total);  // grew while being read
    const char* b = buf.get();
    const char* e = b + have;
    if (!eof) {
      const void* nl = ::memrchr(b, '\n', have);
      if (!nl) continue;  // no complete line yet
      e = static_cast<const char*>(nl) + 1;
    }
    parser.SetWindow(b, e);
    if (!started) {
      parser.Start(std::max(size, total), eof || (total >= size && e == b + have));
      started = true;
    }
    parser.Rows();
    const std::size_t used = static_cast<std::size_t>(parser.position() - b);
    std::memmove(buf.get(), b + used, have - used);
    have -= used;
  }
  return parser.Finish();
}
}  // namespace graspkit::analysis
