#include "storage/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace hemuro::storage {

namespace fs = std::filesystem;

namespace {

std::string cannot(const fs::path& file, const std::string& what) {
  return file.string() + ": cannot be written: " + what;
}

} // namespace

fs::path partial_of(const fs::path& file) {
  fs::path p = file;
  p += ".partial";
  return p;
}

void write_output(const fs::path& file, std::string_view content) {
  const fs::path partial = partial_of(file);
  {
    AppendFile out(partial, true, file);
    out.write(content);
    if (!out.close()) {
      std::error_code ec;
      fs::remove(partial, ec);
      throw OutputError(cannot(file, out.error()));
    }
  }
  std::error_code ec;
  fs::rename(partial, file, ec);
  if (ec) {
    fs::remove(partial, ec);
    throw OutputError(cannot(file, ec.message()));
  }
}

AppendFile::AppendFile(fs::path file, bool truncate, const fs::path& named) : file_(std::move(file)) {
  fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (truncate ? O_TRUNC : 0), 0644);
  if (fd_ < 0) throw OutputError(cannot(named.empty() ? file_ : named, std::strerror(errno)));
}

AppendFile::~AppendFile() { close(); }

void AppendFile::write(std::string_view bytes) {
  std::lock_guard lock{mutex_};
  if (fd_ < 0 || !error_.empty()) return;
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      error_ = std::strerror(errno);
      return;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

bool AppendFile::close() {
  std::lock_guard lock{mutex_};
  if (fd_ >= 0) {
    if (::close(fd_) != 0 && error_.empty()) error_ = std::strerror(errno);
    fd_ = -1;
  }
  return error_.empty();
}

std::string AppendFile::error() const {
  std::lock_guard lock{mutex_};
  return error_;
}

OutputStream::OutputStream(fs::path file, bool append) : file_(std::move(file)), out_(partial_of(file_), !append, file_) {}

OutputStream::~OutputStream() {
  if (!committed_) flush();
}

void OutputStream::write(std::string_view text) {
  std::lock_guard lock{mutex_};
  buffer_.append(text);
  if (buffer_.size() >= (64u << 10)) flush_locked();
}

void OutputStream::flush() {
  std::lock_guard lock{mutex_};
  flush_locked();
}

void OutputStream::flush_locked() {
  out_.write(buffer_);
  buffer_.clear();
}

void OutputStream::commit() {
  std::lock_guard lock{mutex_};
  if (committed_) return;
  flush_locked();
  committed_ = true;
  if (!out_.close()) throw OutputError(cannot(file_, out_.error()));
  std::error_code ec;
  fs::rename(out_.file(), file_, ec);
  if (ec) throw OutputError(cannot(file_, ec.message()));
}

} // namespace hemuro::storage
