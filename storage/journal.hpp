#pragma once
// Append-only journals: each durable actor (a mission owner, a robot agent)
// records its facts in one, and replays it when it restarts. The same
// mechanism serves a crashed actor, a crashed process and a standby on
// another node that can read the file.
//
// A file journal writes every record through to the operating system at once
// (a killed process loses nothing written) and, for the records that must
// survive a power loss, waits for the disk (fdatasync). Records are framed by
// length and CRC-32, so a tail torn by a crash is recognised and cut off.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::storage {

class Journal {
public:
  virtual ~Journal() = default;
  // Appends one record; with `sync`, returns only once it is on stable storage.
  virtual void append(std::string_view record, bool sync) = 0;
  // Every intact record, in the order written. A torn or corrupt tail is dropped (and cut off the file).
  virtual std::vector<std::string> read() = 0;
  // Records dropped as torn by the last read().
  virtual std::size_t torn() const = 0;
};

class JournalStore {
public:
  virtual ~JournalStore() = default;
  // The journal of `name` (e.g. "CStation1.owner"), created empty when new. Thread-safe.
  virtual std::shared_ptr<Journal> open(const std::string& name) = 0;
};

struct FileJournalOptions {
  bool sync = true;  // false: records reach the OS but nobody waits for the disk (chaos campaigns, tests)
};

// Journals as files `<folder>/<name>.journal`; the folder is created. Throws JournalError.
std::shared_ptr<JournalStore> file_journals(const std::filesystem::path& folder, FileJournalOptions options = {});
// Journals in memory, for runs without an output folder.
std::shared_ptr<JournalStore> memory_journals();

class JournalError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

std::uint32_t crc32(std::string_view bytes);

} // namespace hemuro::storage
