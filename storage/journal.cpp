#include "storage/journal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <map>
#include <mutex>
#include <optional>

namespace hemuro::storage {

namespace fs = std::filesystem;

std::uint32_t crc32(std::string_view bytes) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) c = table[(c ^ b) & 0xffu] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

namespace {

constexpr std::string_view header = "hemuro journal 2\n";
constexpr std::string_view older_header = "hemuro journal 1\n";
constexpr std::array<unsigned char, 4> frame_magic{0xF3, 0x9A, 0x4A, 0xB1};
constexpr std::size_t frame_header = 20;  // magic, number, length, header CRC
constexpr std::size_t frame_trailer = 4;  // the record's CRC
constexpr std::size_t max_record = 64u << 20;

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xffu);
}
void put_u64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out += static_cast<char>((v >> (8 * i)) & 0xffu);
}
std::uint64_t get_le(const char* p, int bytes) {
  std::uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}

std::string errno_text() { return std::strerror(errno); }

struct FrameHeader {
  std::uint64_t number = 0;
  std::uint32_t length = 0;
};

// The frame header at `at`, when a whole one checks there.
std::optional<FrameHeader> header_at(std::string_view d, std::size_t at) {
  if (at > d.size() || d.size() - at < frame_header) return std::nullopt;
  if (std::memcmp(d.data() + at, frame_magic.data(), frame_magic.size()) != 0) return std::nullopt;
  if (crc32(d.substr(at, 16)) != get_le(d.data() + at + 16, 4)) return std::nullopt;
  FrameHeader h{get_le(d.data() + at + 4, 8), static_cast<std::uint32_t>(get_le(d.data() + at + 12, 4))};
  if (h.length > max_record) return std::nullopt;
  return h;
}

// The next position after `at` where a frame header checks, or npos.
std::size_t next_header(std::string_view d, std::size_t at) {
  for (std::size_t p = at + 1; p < d.size(); ++p) {
    const void* hit = std::memchr(d.data() + p, frame_magic[0], d.size() - p);
    if (!hit) return std::string_view::npos;
    p = static_cast<std::size_t>(static_cast<const char*>(hit) - d.data());
    if (header_at(d, p)) return p;
  }
  return std::string_view::npos;
}

// What is left at `at` is the beginning of a frame that was never finished.
bool unfinished_frame(std::string_view d, std::size_t at) {
  const std::size_t n = std::min(d.size() - at, frame_magic.size());
  return d.size() - at < frame_header && std::memcmp(d.data() + at, frame_magic.data(), n) == 0;
}

struct Parsed {
  JournalRecovery recovery;
  std::uint64_t last_number = 0;  // of the last frame seen (intact or damaged)
};

Parsed parse(std::string_view d, const std::string& name) {
  if (d.substr(0, older_header.size()) == older_header)
    throw JournalHeaderError(name + ": a journal of an older hemuro (format 1), which this one cannot read");
  if (d.substr(0, header.size()) != header)
    throw JournalHeaderError(name + ": not a hemuro journal (its header is not \"hemuro journal 2\")");
  Parsed p;
  auto& r = p.recovery;
  std::size_t at = header.size();
  while (at < d.size()) {
    if (const auto h = header_at(d, at)) {
      const std::size_t end = at + frame_header + h->length + frame_trailer;
      if (end > d.size()) {  // a genuine length that runs past the end: the last write was cut short
        r.torn_bytes = d.size() - at;
        break;
      }
      const std::string_view record = d.substr(at + frame_header, h->length);
      if (crc32(record) == get_le(d.data() + at + frame_header + h->length, 4)) {
        r.records.emplace_back(record);
      } else {
        r.damage.push_back({r.records.size(), h->number, h->number, at, end - at, "its checksum does not match"});
      }
      p.last_number = h->number;
      at = end;
      continue;
    }
    const std::size_t next = next_header(d, at);
    if (next == std::string_view::npos && unfinished_frame(d, at)) {
      r.torn_bytes = d.size() - at;
      break;
    }
    const std::uint64_t first = p.last_number + 1;
    std::uint64_t last = first;
    if (next != std::string_view::npos) {
      const auto h = header_at(d, next);
      if (h->number > first) last = h->number - 1;
    }
    const std::size_t end = next == std::string_view::npos ? d.size() : next;
    r.damage.push_back({r.records.size(), first, last, at, end - at, "its frame is unreadable"});
    p.last_number = last;
    at = end;
  }
  return p;
}

std::string frame(std::uint64_t number, std::string_view record) {
  std::string out;
  out.reserve(record.size() + frame_header + frame_trailer);
  out.append(reinterpret_cast<const char*>(frame_magic.data()), frame_magic.size());
  put_u64(out, number);
  put_u32(out, static_cast<std::uint32_t>(record.size()));
  put_u32(out, crc32(out));
  out.append(record);
  put_u32(out, crc32(record));
  return out;
}

void write_all(int fd, std::string_view bytes, const fs::path& file) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw JournalError(file.string() + ": cannot write: " + errno_text());
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

// A whole new file, on the disk before this returns.
void write_durably(const fs::path& file, std::string_view bytes) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw JournalError(file.string() + ": cannot be created: " + errno_text());
  try {
    write_all(fd, bytes, file);
    if (::fsync(fd) != 0) throw JournalError(file.string() + ": fsync failed: " + errno_text());
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw JournalError(file.string() + ": cannot be closed: " + errno_text());
}

void sync_folder(const fs::path& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

class FileJournal final : public Journal {
public:
  FileJournal(fs::path file, bool sync) : file_(std::move(file)), sync_(sync) {
    reopen();
    struct stat st{};
    if (::fstat(fd_, &st) != 0) throw JournalError(file_.string() + ": cannot stat the journal: " + errno_text());
    const auto size = static_cast<std::size_t>(st.st_size);
    if (size == 0 || (size < header.size() && slurp() == header.substr(0, size))) {
      // New, or a header whose write was cut short: start afresh.
      if (size > 0 && ::ftruncate(fd_, 0) != 0) throw JournalError(file_.string() + ": cannot reset: " + errno_text());
      write_all(fd_, header, file_);
      if (sync_) ::fdatasync(fd_);
      return;
    }
    try {
      next_ = parse(slurp(), file_.string()).last_number + 1;
    } catch (const JournalHeaderError&) {
      // Said by recover(), when the owner reads it.
    }
  }
  ~FileJournal() override {
    if (fd_ >= 0) ::close(fd_);
  }

  void append(std::string_view record, bool sync) override {
    if (record.size() > max_record) throw JournalError(file_.string() + ": a record of " + std::to_string(record.size()) + " bytes is too large");
    std::lock_guard lock{mutex_};
    write_all(fd_, frame(next_++, record), file_);
    if (sync && sync_ && ::fdatasync(fd_) != 0)
      throw JournalError(file_.string() + ": fdatasync failed: " + errno_text());
  }

  std::vector<std::string> read() override { return recover().records; }

  JournalRecovery recover() override {
    std::lock_guard lock{mutex_};
    const std::string data = slurp();
    Parsed p = parse(data, file_.string());
    torn_ = p.recovery.torn_bytes > 0 ? 1 : 0;
    if (!p.recovery.damage.empty()) {
      p.recovery.kept_aside = keep_aside(data);
      rewrite(p.recovery.records);
    } else if (p.recovery.torn_bytes > 0) {
      const auto good = static_cast<off_t>(data.size() - p.recovery.torn_bytes);
      if (::ftruncate(fd_, good) != 0) throw JournalError(file_.string() + ": cannot cut off a torn tail: " + errno_text());
      if (sync_) ::fdatasync(fd_);
      next_ = p.last_number + 1;
    } else {
      next_ = p.last_number + 1;
    }
    return std::move(p.recovery);
  }

  std::size_t torn() const override { return torn_; }

private:
  void reopen() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw JournalError(file_.string() + ": cannot open the journal: " + errno_text());
  }

  std::string slurp() {
    std::string data;
    char buf[1 << 16];
    if (::lseek(fd_, 0, SEEK_SET) < 0) throw JournalError(file_.string() + ": cannot seek: " + errno_text());
    for (;;) {
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw JournalError(file_.string() + ": cannot read: " + errno_text());
      }
      if (n == 0) return data;
      data.append(buf, static_cast<std::size_t>(n));
    }
  }

  // The damaged file, whole, under the first free `<name>.damaged-N`.
  fs::path keep_aside(std::string_view data) {
    for (int n = 1;; ++n) {
      fs::path aside = file_;
      aside += ".damaged-" + std::to_string(n);
      std::error_code ec;
      if (fs::exists(aside, ec)) continue;
      write_durably(aside, data);
      return aside;
    }
  }

  // The intact records, renumbered, in place of the damaged file (which is already kept aside).
  void rewrite(const std::vector<std::string>& records) {
    std::string bytes{header};
    std::uint64_t number = 0;
    for (const auto& r : records) bytes += frame(++number, r);
    fs::path temporary = file_;
    temporary += ".recovering";
    write_durably(temporary, bytes);
    std::error_code ec;
    fs::rename(temporary, file_, ec);
    if (ec) throw JournalError(file_.string() + ": cannot put the recovered journal in place: " + ec.message());
    sync_folder(file_.parent_path());
    reopen();
    next_ = number + 1;
  }

  fs::path file_;
  bool sync_;
  int fd_ = -1;
  std::mutex mutex_;
  std::uint64_t next_ = 1;
  std::size_t torn_ = 0;
};

// Keeps names to one safe path component.
std::string file_name(const std::string& name) {
  std::string out;
  for (unsigned char c : name) {
    if (std::isalnum(c) || c == '_' || c == '-' || c == '.') out += static_cast<char>(c);
    else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02x", c);
      out += hex;
    }
  }
  if (out.empty() || out[0] == '.') out = "%" + out;
  return out + ".journal";
}

class FileStore final : public JournalStore {
public:
  FileStore(fs::path folder, FileJournalOptions options) : folder_(std::move(folder)), options_(options) {
    std::error_code ec;
    fs::create_directories(folder_, ec);
    if (ec) throw JournalError(folder_.string() + ": cannot create the journal folder: " + ec.message());
  }
  std::shared_ptr<Journal> open(const std::string& name) override {
    std::lock_guard lock{mutex_};
    auto& j = journals_[name];
    if (!j) j = std::make_shared<FileJournal>(folder_ / file_name(name), options_.sync);
    return j;
  }

private:
  fs::path folder_;
  FileJournalOptions options_;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Journal>> journals_;
};

class MemoryJournal final : public Journal {
public:
  void append(std::string_view record, bool) override {
    std::lock_guard lock{mutex_};
    records_.emplace_back(record);
  }
  std::vector<std::string> read() override {
    std::lock_guard lock{mutex_};
    return records_;
  }
  std::size_t torn() const override { return 0; }

private:
  std::mutex mutex_;
  std::vector<std::string> records_;
};

class MemoryStore final : public JournalStore {
public:
  std::shared_ptr<Journal> open(const std::string& name) override {
    std::lock_guard lock{mutex_};
    auto& j = journals_[name];
    if (!j) j = std::make_shared<MemoryJournal>();
    return j;
  }

private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<Journal>> journals_;
};

} // namespace

std::string describe(const JournalDamage& d) {
  const std::string records = d.first == d.last ? "record " + std::to_string(d.first)
                                                : "records " + std::to_string(d.first) + "-" + std::to_string(d.last);
  return records + " at byte " + std::to_string(d.offset) + " (" + d.what + ")";
}

std::string_view journal_header() { return header; }

std::string journal_frame(std::uint64_t number, std::string_view record) { return frame(number, record); }

JournalRecovery parse_journal(std::string_view bytes, const std::string& name) { return parse(bytes, name).recovery; }

std::shared_ptr<JournalStore> file_journals(const fs::path& folder, FileJournalOptions options) {
  return std::make_shared<FileStore>(folder, options);
}

std::shared_ptr<JournalStore> memory_journals() { return std::make_shared<MemoryStore>(); }

} // namespace hemuro::storage
