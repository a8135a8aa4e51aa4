#include "graspkit/models/file_io.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "graspkit/models/error.hpp"

namespace graspkit {
namespace fs = std::filesystem;

std::string ReadFile(const fs::path& path, std::size_t max_bytes) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string(), "file not found or not a regular file");
  const auto size = fs::file_size(path, ec);
  if (ec) throw InputError(path.string(), "cannot read the file size: " + ec.message());
  if (size > max_bytes)
    throw InputError(path.string(), "file is " + std::to_string(size) + " bytes, over the limit of " +
                                        std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), "cannot open the file for reading");
  std::string data(static_cast<std::size_t>(size), '\0');
  in.read(data.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::size_t>(in.gcount()) != size) throw InputError(path.string(), "short read");
  return data;
}

namespace {
// Written by the guards (any thread), read by the signal handler: a slot's state is 0 free, 1
// being filled, 2 live. std::atomic<int> is lock-free here, and unlink(2) is async-signal-safe.
constexpr int kTempSlots = 256;
struct TempSlot {
  std::atomic<int> state{0};
  char path[4096];
};
TempSlot g_temp_slots[kTempSlots];
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void UnlinkTemporariesAndDie(int sig) {
  for (auto& s : g_temp_slots)
    if (s.state.load() == 2) ::unlink(s.path);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);
}
}  // namespace

TempFileGuard::TempFileGuard(const fs::path& path) {
  const std::string& p = path.native();
  if (p.size() >= sizeof(TempSlot::path)) return;
  for (int i = 0; i < kTempSlots; ++i) {
    int expected = 0;
    if (!g_temp_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_temp_slots[i].path, p.c_str(), p.size() + 1);
    g_temp_slots[i].state.store(2);
    slot_ = i;
    return;
  }
}

TempFileGuard::~TempFileGuard() {
  if (slot_ >= 0) g_temp_slots[slot_].state.store(0);
}

void RemoveTemporariesOnSignal() {
  struct sigaction sa {};
  sa.sa_handler = UnlinkTemporariesAndDie;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    // A signal the caller ignores stays ignored (`nohup`, a background job's SIGINT): the run
    // goes on as it did, rather than stopping on a hang-up nobody meant for it.
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &sa, nullptr);
  }
}

namespace {
std::atomic<int> g_stop_signal{0};
constexpr int kStopSignals[3] = {SIGINT, SIGTERM, SIGHUP};
extern "C" void RecordStop(int sig) { g_stop_signal.store(sig); }
}  // namespace

DeferredStop::DeferredStop() {
  g_stop_signal.store(0);
  struct sigaction sa {};
  sa.sa_handler = RecordStop;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (int i = 0; i < 3; ++i) {
    ::sigaction(kStopSignals[i], nullptr, &old_[i]);
    if (old_[i].sa_handler != SIG_IGN) ::sigaction(kStopSignals[i], &sa, nullptr);  // ignored stays ignored
  }
}

DeferredStop::~DeferredStop() {
  for (int i = 0; i < 3; ++i) ::sigaction(kStopSignals[i], &old_[i], nullptr);
  // A stop asked for after the job's last look at requested() (its final renames) is not lost:
  // the process ends by it now, through the earlier handlers.
  if (const int sig = g_stop_signal.exchange(0); sig != 0) ::raise(sig);
}

bool DeferredStop::requested() const { return g_stop_signal.load() != 0; }

void DeferredStop::Die() {
  const int sig = g_stop_signal.exchange(0);
  for (int i = 0; i < 3; ++i) ::sigaction(kStopSignals[i], &old_[i], nullptr);
  ::raise(sig != 0 ? sig : SIGTERM);
  std::_Exit(128 + (sig != 0 ? sig : SIGTERM));  // a handler that returned (none of ours does)
}

void WriteFileAtomic(const fs::path& path, std::string_view content) {
  if (path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(path.parent_path(), ec);
    if (ec)
      throw InputError(path.string(),
                       "cannot create its folder " + path.parent_path().string() + ": " + ec.message());
  }
  fs::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  const TempFileGuard guard(tmp);  // before the file exists: a signal may come at any point
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(path.string(), std::string("cannot be written (creating ") + tmp.filename().string() +
                                          " beside it: " + std::strerror(errno) + ")");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw InputError(path.string(), "cannot be written (writing " + tmp.filename().string() + " failed)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path.string() + ": cannot rename the temporary file into place: " + ec.message());
  }
}

std::string SeparatorHint(const std::vector<std::string>& header) {
  if (header.size() != 1) return "";
  for (const char sep : {';', '\t', '|', ' '})
    if (header[0].find(sep) != std::string::npos)
      return std::string(" (one cell: the file seems separated by ") +
             (sep == '\t'  ? std::string("tabs")
              : sep == ' ' ? std::string("spaces")
                           : std::string("'") + sep + "'") +
             "; graspkit reads comma-separated values with '.' decimals)";
  return "";
}

std::string FormatNumber(double v) {
  if (std::isnan(v)) return "";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

namespace {

// A cell as CSV text: quoted (quotes doubled) only when it holds a comma, quote or line break.
std::string CsvCell(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  q += '"';
  return q;
}

}  // namespace

CsvWriter::CsvWriter(std::vector<std::string> header) : ncols_(header.size()) {
  // Header cells too: a condition key "a,b" (trial.yaml) made a trials.csv of one column more
  // in the header than in its rows.
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (i) out_ += ',';
    out_ += CsvCell(header[i]);
  }
  out_ += '\n';
}

CsvWriter& CsvWriter::Row() {
  assert(!in_row_ || col_ == ncols_);
  if (in_row_) out_ += '\n';
  in_row_ = true;
  col_ = 0;
  return *this;
}

void CsvWriter::Cell(std::string_view text) {
  assert(in_row_ && col_ < ncols_);
  if (col_++) out_ += ',';
  out_ += text;
}

CsvWriter& CsvWriter::Add(double v) {
  Cell(FormatNumber(v));
  return *this;
}

CsvWriter& CsvWriter::Add(long long v) {
  Cell(std::to_string(v));
  return *this;
}

CsvWriter& CsvWriter::Add(std::string_view s) {
  Cell(CsvCell(s));
  return *this;
}

CsvWriter& CsvWriter::Empty() {
  Cell("");
  return *this;
}

std::string CsvWriter::str() const {
  assert(!in_row_ || col_ == ncols_);
  return in_row_ ? out_ + '\n' : out_;
}

void CsvWriter::WriteAtomic(const fs::path& path) const { WriteFileAtomic(path, str()); }

fs::path ResolveInside(const fs::path& folder, const std::string& name, const std::string& yaml_file,
                       const std::string& field) {
  fs::path p(name);
  if (name.empty()) throw InputError(yaml_file, 0, field, "empty file name");
  if (p.is_absolute()) throw InputError(yaml_file, 0, field, "absolute path '" + name + "' is not allowed; give a name inside the folder");
  fs::path norm = p.lexically_normal();
  for (const auto& part : norm) {
    if (part == "..") throw InputError(yaml_file, 0, field, "path '" + name + "' escapes its folder ('..' is not allowed)");
  }
  return folder / norm;
}

namespace {
// Whether a file can be created in an existing folder, tried for real (in place of access(W_OK),
// which answers yes to root everywhere: /proc, a read-only bind mount seen through a writable one;
// a whole tune or analyze ran before the write failed). errno says why not.
bool CanCreateFileIn(const fs::path& folder) {
  const fs::path probe = folder / (".graspkit-probe." + std::to_string(::getpid()));
  const TempFileGuard guard(probe);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return errno == EEXIST;  // a probe of this process already there: writable
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

// What stops `folder` from being an output folder, "" if nothing; `it` names the folder itself in
// the message ("it" for the folder the user gave, its path for the folder of a file they gave).
std::string OutputFolderProblem(const fs::path& folder, const std::string& it) {
  std::error_code ec;
  const auto status = fs::status(folder, ec);
  if (fs::exists(status)) {
    if (!fs::is_directory(status))
      return it.empty() ? "exists and is not a folder" : it + " is a file, not a folder";
    if (!CanCreateFileIn(folder))
      return "cannot write into " + (it.empty() ? std::string("it") : it) + " (" + std::strerror(errno) + ")";
    return "";
  }
  // The nearest existing path above: create_directories would have to make the rest.
  // Named as the user gave the path (relative stays relative; "" is the working folder).
  fs::path above = folder.parent_path();
  while (!above.empty() && above.has_relative_path() && !fs::exists(above, ec)) above = above.parent_path();
  if (above.empty()) above = ".";
  if (!fs::exists(above, ec)) return "";  // nothing above exists: CreateOutputFolder says why
  if (!fs::is_directory(above, ec)) return above.string() + " is a file, not a folder";
  if (!CanCreateFileIn(above))
    return "cannot write into " + above.string() + " (" + std::strerror(errno) + ")";
  return "";
}
}  // namespace

void CheckOutputFolder(const fs::path& folder, const std::string& field) {
  if (folder.empty()) throw InputError("options", 0, field, "an output folder is required");
  if (const std::string why = OutputFolderProblem(folder, ""); !why.empty())
    throw InputError(folder.string(), 0, field, why);
}

void CreateOutputFolder(const fs::path& folder, const std::string& field) {
  CheckOutputFolder(folder, field);
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec) throw InputError(folder.string(), 0, field, "cannot create the folder: " + ec.message());
}

void CheckOutputFile(const fs::path& file, const std::string& field) {
  std::error_code ec;
  if (file.empty()) throw InputError("options", 0, field, "an output file is required");
  if (fs::is_directory(file, ec))
    throw InputError(file.string(), 0, field, "is a folder; expected a file name");
  // The folder's problems are the file's: name the file the user gave.
  const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (const std::string why = OutputFolderProblem(folder, folder.string()); !why.empty())
    throw InputError(file.string(), 0, field, why);
}

bool IsSameOrInside(const fs::path& path, const fs::path& folder) {
  if (path.empty() || folder.empty()) return false;  // "" names nothing (it resolved to "", a prefix of all)
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec || c.empty()) return false;  // unresolvable (a link loop): no path is inside it
  const fs::path p = fs::weakly_canonical(fs::absolute(folder, ec), ec);
  if (ec || p.empty()) return false;
  auto ci = c.begin();
  for (auto pi = p.begin(); pi != p.end(); ++pi, ++ci) {
    if (pi->empty()) continue;  // a trailing separator
    if (ci == c.end() || *ci != *pi) return false;
  }
  return true;
}

void CheckOutputApartFromInputs(const fs::path& out, const std::vector<fs::path>& inputs,
                                const std::string& field) {
  std::error_code ec;
  for (const fs::path& in : inputs) {
    if (in.empty()) continue;
    const bool folder = fs::is_directory(in, ec);
    std::string why;
    if (IsSameOrInside(out, in) && IsSameOrInside(in, out))
      why = "is the input " + in.string() + "; outputs never overwrite an input";
    else if (folder && IsSameOrInside(out, in))
      why = "is inside the input folder " + in.string() + "; outputs never go into an input";
    else if (IsSameOrInside(in, out))
      why = "holds the input " + in.string() + "; outputs never go into an input's folder";
    if (!why.empty()) throw InputError(out.string(), 0, field, why);
  }
}

void CheckOutputNames(const fs::path& folder, const std::vector<std::string>& names,
                      const std::string& field) {
  std::error_code ec;
  for (const std::string& name : names) {
    const bool want_folder = !name.empty() && name.back() == '/';
    const fs::path p = folder / (want_folder ? name.substr(0, name.size() - 1) : name);
    const auto st = fs::symlink_status(p, ec);
    if (ec || !fs::exists(st)) continue;
    if (want_folder && !fs::is_directory(fs::status(p, ec)))
      throw InputError(p.string(), 0, field,
                       "is not a folder: the command writes its folder there; move it away");
    if (!want_folder && !fs::is_regular_file(fs::status(p, ec)))
      throw InputError(
          p.string(), 0, field,
          std::string(fs::is_directory(fs::status(p, ec)) ? "is a folder" : "is not a regular file") +
              ", not a file: the command writes its file there; move it away");
  }
}

void RemoveOwnFiles(const fs::path& folder, std::initializer_list<std::string_view> names,
                    std::initializer_list<std::string_view> extensions) {
  std::error_code ec;
  for (const auto name : names)
    for (const auto ext : extensions) fs::remove(folder / (std::string(name) + std::string(ext)), ec);
}

void RemoveFilesWithExtensions(const fs::path& folder, std::initializer_list<std::string_view> extensions) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  std::vector<fs::path> old;  // collected first: removing while iterating is unspecified
  for (const auto& e : fs::directory_iterator(folder, ec))
    for (const auto ext : extensions)
      if (e.is_regular_file(ec) && e.path().extension() == ext) old.push_back(e.path());
  for (const auto& p : old) fs::remove(p, ec);
}

bool HoldsOnlyFiles(const fs::path& folder, const std::vector<std::string>& names) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return false;
  fs::directory_iterator it(folder, ec), end;
  if (ec) return false;
  for (; it != end; it.increment(ec)) {
    if (ec) return false;
    const std::string name = it->path().filename().string();
    if (!it->is_regular_file(ec) || std::find(names.begin(), names.end(), name) == names.end()) return false;
  }
  return !ec;
}

}  // namespace graspkit
