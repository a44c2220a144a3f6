#include "storage/journal.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>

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

constexpr std::string_view magic = "hemuro journal 1\n";
constexpr std::size_t max_record = 64u << 20;

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xffu);
}

std::uint32_t get_u32(const char* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  return v;
}

std::string errno_text() { return std::strerror(errno); }

// Splits framed records; returns the offset after the last intact one.
std::size_t parse(const std::string& data, std::size_t from, std::vector<std::string>& records, std::size_t& torn) {
  std::size_t at = from;
  torn = 0;
  while (at < data.size()) {
    if (data.size() - at < 8) break;
    const std::uint32_t length = get_u32(data.data() + at);
    const std::uint32_t crc = get_u32(data.data() + at + 4);
    if (length > max_record || data.size() - at - 8 < length) break;
    std::string record = data.substr(at + 8, length);
    if (crc32(record) != crc) break;
    records.push_back(std::move(record));
    at += 8 + length;
  }
  if (at < data.size()) torn = 1;
  return at;
}

class FileJournal final : public Journal {
public:
  FileJournal(fs::path file, bool sync) : file_(std::move(file)), sync_(sync) {
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw JournalError(file_.string() + ": cannot open the journal: " + errno_text());
    struct stat st{};
    if (::fstat(fd_, &st) == 0 && st.st_size == 0) {
      write_all(magic);
      if (sync_) ::fdatasync(fd_);
    }
  }
  ~FileJournal() override {
    if (fd_ >= 0) ::close(fd_);
  }

  void append(std::string_view record, bool sync) override {
    if (record.size() > max_record) throw JournalError(file_.string() + ": a record of " + std::to_string(record.size()) + " bytes is too large");
    std::string frame;
    frame.reserve(record.size() + 8);
    put_u32(frame, static_cast<std::uint32_t>(record.size()));
    put_u32(frame, crc32(record));
    frame.append(record);
    std::lock_guard lock{mutex_};
    write_all(frame);
    if (sync && sync_ && ::fdatasync(fd_) != 0)
      throw JournalError(file_.string() + ": fdatasync failed: " + errno_text());
  }

  std::vector<std::string> read() override {
    std::lock_guard lock{mutex_};
    std::string data;
    char buf[1 << 16];
    if (::lseek(fd_, 0, SEEK_SET) < 0) throw JournalError(file_.string() + ": cannot seek: " + errno_text());
    for (;;) {
      const ssize_t n = ::read(fd_, buf, sizeof buf);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw JournalError(file_.string() + ": cannot read: " + errno_text());
      }
      if (n == 0) break;
      data.append(buf, static_cast<std::size_t>(n));
    }
    std::vector<std::string> records;
    if (data.compare(0, magic.size(), magic) != 0)
      throw JournalError(file_.string() + ": not a hemuro journal (bad header)");
    const std::size_t good = parse(data, magic.size(), records, torn_);
    if (good < data.size() && ::ftruncate(fd_, static_cast<off_t>(good)) != 0)
      throw JournalError(file_.string() + ": cannot cut off a torn tail: " + errno_text());
    return records;
  }

  std::size_t torn() const override { return torn_; }

private:
  void write_all(std::string_view bytes) {
    while (!bytes.empty()) {
      const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
      if (n < 0) {
        if (errno == EINTR) continue;
        throw JournalError(file_.string() + ": cannot write: " + errno_text());
      }
      bytes.remove_prefix(static_cast<std::size_t>(n));
    }
  }

  fs::path file_;
  bool sync_;
  int fd_ = -1;
  std::mutex mutex_;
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

std::shared_ptr<JournalStore> file_journals(const fs::path& folder, FileJournalOptions options) {
  return std::make_shared<FileStore>(folder, options);
}

std::shared_ptr<JournalStore> memory_journals() { return std::make_shared<MemoryStore>(); }

} // namespace hemuro::storage
