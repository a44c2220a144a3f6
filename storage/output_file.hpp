#pragma once
// Output files that are never left truncated under their names (a run's summary.json, missions.csv,
// history.jsonl, report.html, ...): each is written to `<name>.partial` beside it, every write and the
// close checked, then renamed into place. An error names the file and the system's cause
// ("out/x/summary.json: cannot be written: No space left on device"); the partial file is removed and
// an earlier file of that name is left as it was.

#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hemuro::storage {

class OutputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// `<file>.partial`: where a file is written until it is complete.
std::filesystem::path partial_of(const std::filesystem::path& file);

// The whole file at once. Throws OutputError.
void write_output(const std::filesystem::path& file, std::string_view content);

// A file appended to as things happen, each write through to the operating system at once (a killed
// process loses nothing written). Errors do not throw: the first is kept (later writes are dropped).
class AppendFile {
public:
  // Throws OutputError (naming `named`, the file it stands for, when given) when the file cannot be
  // opened; `truncate`: start it empty.
  AppendFile(std::filesystem::path file, bool truncate, const std::filesystem::path& named = {});
  ~AppendFile();
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  void write(std::string_view bytes);
  // Closes it; false (and error() says why) when a write or the close failed. Thread-safe, as write is.
  bool close();
  std::string error() const;   // "" when every write went through
  const std::filesystem::path& file() const { return file_; }

private:
  std::filesystem::path file_;
  int fd_ = -1;
  mutable std::mutex mutex_;
  std::string error_;
};

// A file written piece by piece while a run goes on (events.log): to `<name>.partial`, buffered, until
// commit() renames it into place. A partial file left by a process that died is continued with `append`.
class OutputStream {
public:
  OutputStream(std::filesystem::path file, bool append);   // throws OutputError
  ~OutputStream();                                         // uncommitted: the partial file stays
  void write(std::string_view text);
  void flush();
  // Flushes, closes and renames it into place; throws OutputError naming the file and the first error.
  void commit();
  const std::filesystem::path& file() const { return file_; }

private:
  void flush_locked();
  std::filesystem::path file_;
  AppendFile out_;
  std::mutex mutex_;
  std::string buffer_;
  bool committed_ = false;
};

} // namespace hemuro::storage
