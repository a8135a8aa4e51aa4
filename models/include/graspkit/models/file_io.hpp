#pragma once
// Small, shared file utilities: atomic writes (temp file + rename, so nothing is ever
// half-written), bounded reads, and a CSV writer with round-trip-exact numbers.
#include <signal.h>

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace graspkit {

/// Largest input file any reader accepts unless told otherwise (refused with a message above it).
inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{1} << 30;  // 1 GiB

/// Reads a whole file; throws InputError (naming the file) if missing, unreadable or larger
/// than max_bytes.
std::string ReadFile(const std::filesystem::path& path, std::size_t max_bytes = kDefaultMaxInputBytes);

/// Writes `content` to `path` atomically: into `path.tmp.<pid>` in the same folder, then rename.
/// Creates parent folders (a parent that cannot be one, e.g. a file in the way, is an InputError
/// naming `path`); other failures are InputErrors naming `path` too. The temporary is guarded
/// (TempFileGuard).
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

/// A temporary file being written (WriteFileAtomic's, a figure's): while the guard lives, a
/// SIGINT, SIGTERM or SIGHUP removes it before the process ends (RemoveTemporariesOnSignal), so a
/// stopped run leaves no `*.tmp*` file behind. Best effort: 256 files at once, paths < 4 KiB.
class TempFileGuard {
 public:
  explicit TempFileGuard(const std::filesystem::path& path);
  ~TempFileGuard();
  TempFileGuard(const TempFileGuard&) = delete;
  TempFileGuard& operator=(const TempFileGuard&) = delete;

 private:
  int slot_ = -1;
};
/// Installs the handlers of SIGINT, SIGTERM and SIGHUP that unlink the guarded temporaries and
/// then end the process by the same signal (its default action). `grasp` calls it first thing.
void RemoveTemporariesOnSignal();

/// While it lives, SIGINT, SIGTERM and SIGHUP only record that a stop was asked for, so a long
/// job writing a folder of files can finish the files it is on, remove the unfinished folder and
/// then end by that signal (Die) — a folder tree cannot be removed from a signal handler. The
/// earlier handlers come back when it goes, and a stop recorded but not acted on is raised then.
/// A signal already ignored stays ignored. One at a time (not nested).
class DeferredStop {
 public:
  DeferredStop();
  ~DeferredStop();
  DeferredStop(const DeferredStop&) = delete;
  DeferredStop& operator=(const DeferredStop&) = delete;
  /// A stop was asked for (async-signal-safe flag; any thread may poll it).
  bool requested() const;
  /// Puts the earlier handlers back and raises the signal that asked for the stop (with
  /// RemoveTemporariesOnSignal's handlers: temporaries unlinked, the process ends by the signal).
  [[noreturn]] void Die();

 private:
  struct sigaction old_[3];
};

/// Checks, before any work and without creating anything, that `folder` can be an output folder:
/// it is a folder or does not exist yet, and the nearest existing folder above it is a folder we
/// may write into. Throws InputError(folder, field, …): "exists and is not a folder",
/// "<ancestor> is a file, not a folder", "cannot write into <ancestor> (<reason>)".
void CheckOutputFolder(const std::filesystem::path& folder, const std::string& field);
/// CheckOutputFolder, then creates the folder (and those above it); a failure is an InputError
/// ("cannot create the folder: <reason>").
void CreateOutputFolder(const std::filesystem::path& folder, const std::string& field);
/// The same for an output file: `file` is not a folder, and its folder passes CheckOutputFolder.
void CheckOutputFile(const std::filesystem::path& file, const std::string& field);

/// Whether `path` is `folder` or lies inside it, both resolved (absolute, "..", symlinks of the
/// parts that exist). An empty path names nothing: false.
bool IsSameOrInside(const std::filesystem::path& path, const std::filesystem::path& folder);
/// Refuses an output (file or folder) that would overwrite or go into an input: `out` is one of
/// `inputs` or lies inside one (an input folder), or holds one (an output folder around an input
/// file). InputError(out, field, "is the input …" / "is inside the input folder …" / "holds the
/// input …"; outputs never overwrite or go into an input).
void CheckOutputApartFromInputs(const std::filesystem::path& out,
                                const std::vector<std::filesystem::path>& inputs, const std::string& field);

/// Refuses, before any work, a command's own output name in `folder` that is taken by the wrong
/// kind of entry: a name ending in '/' must be a folder if it exists, any other a regular file
/// (a folder named metrics.csv made simulate fail after writing the time series). InputError
/// (folder/name, field, "is a folder, not a file: …" / "is not a folder: …").
void CheckOutputNames(const std::filesystem::path& folder, const std::vector<std::string>& names,
                      const std::string& field);

/// An earlier run's outputs, so a folder written into again holds this run's files only (errors
/// ignored; a file that is not there is fine): `folder/<name><ext>` for each name and extension.
void RemoveOwnFiles(const std::filesystem::path& folder, std::initializer_list<std::string_view> names,
                    std::initializer_list<std::string_view> extensions);
/// Every regular file directly in `folder` whose extension (".png") is one of `extensions`.
void RemoveFilesWithExtensions(const std::filesystem::path& folder,
                               std::initializer_list<std::string_view> extensions);
/// Whether every entry of `folder` is a regular file named one of `names` (an empty folder does;
/// a path that is not a readable folder does not): an earlier, cut-off run's outputs, told from a
/// folder of someone else's files.
bool HoldsOnlyFiles(const std::filesystem::path& folder, const std::vector<std::string>& names);

/// Shortest decimal text that parses back to exactly `v` (std::to_chars); "" for NaN.
std::string FormatNumber(double v);

/// For a "missing column" message: when a CSV header read as one cell holds a ';', a tab, a '|' or a space,
/// the file is separated by that (a spreadsheet in a decimal-comma locale writes ';'), and this
/// returns " (one cell: the file seems separated by ';'; …)" to append; else "".
std::string SeparatorHint(const std::vector<std::string>& header);

/// Builds a CSV document in memory and writes it atomically. Cells are quoted only when needed.
class CsvWriter {
 public:
  explicit CsvWriter(std::vector<std::string> header);
  /// Starts a new row; then call Add() once per column.
  CsvWriter& Row();
  CsvWriter& Add(double v);
  CsvWriter& Add(long long v);
  CsvWriter& Add(int v) { return Add(static_cast<long long>(v)); }
  CsvWriter& Add(std::size_t v) { return Add(static_cast<long long>(v)); }
  CsvWriter& Add(std::string_view s);
  CsvWriter& Add(const char* s) { return Add(std::string_view(s)); }
  CsvWriter& Empty();
  std::size_t columns() const { return ncols_; }
  /// The document so far (header + complete rows). Asserts the last row is complete.
  std::string str() const;
  void WriteAtomic(const std::filesystem::path& path) const;

 private:
  void Cell(std::string_view text);
  std::string out_;
  std::size_t ncols_ = 0;
  std::size_t col_ = 0;
  bool in_row_ = false;
};

/// Resolves `name` (from a YAML file) inside `folder`: refuses absolute paths and any path that
/// escapes the folder (`..`), throwing InputError(yaml_file, field, ...).
std::filesystem::path ResolveInside(const std::filesystem::path& folder, const std::string& name,
                                    const std::string& yaml_file, const std::string& field);

}  // namespace graspkit
