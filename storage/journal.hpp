#pragma once
// Append-only journals: each durable actor (a mission owner, a robot agent)
// records its facts in one, and replays it when it restarts. The same
// mechanism serves a crashed actor, a crashed process (`hemuro run --resume`)
// and a standby on another node that can read the file.
//
// A file journal writes every record through to the operating system at once
// (a killed process loses nothing written) and, for the records that must
// survive a power loss, waits for the disk (fdatasync).
//
// The file: the header line "hemuro journal 2\n", then one frame per record:
//
//   magic (4 bytes: F3 9A 4A B1) | number (u64, 1 = the first record written) | length (u32)
//   | header CRC-32 (of the 16 bytes before it) | the record (length bytes) | CRC-32 of the record
//
// all little-endian. A frame whose header checks but whose record does not is damaged, and skipped by
// its length; one whose header does not check is damaged too, and the reader resynchronises on the
// next position where a whole header checks (magic and CRC: a false match is a 1 in 2^64 chance). The
// numbers say how many records a damaged stretch held. Only a last frame that ends before its length
// (a write the process did not finish) is a torn tail; it is the only thing ever cut off. When a
// record is damaged, the file is kept aside as `<name>.journal.damaged-N` and the intact records are
// written, renumbered, to `<name>.journal` (through a temporary file: there is always a whole copy on
// the disk), so that no intact record ever leaves the disk. A header that is not a journal's cannot be
// mended by a restart: JournalHeaderError.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::storage {

// A stretch of a journal that could not be read.
struct JournalDamage {
  std::size_t after = 0;        // intact records before it (it lies between records[after - 1] and records[after])
  std::uint64_t first = 0;      // the numbers of the records it held (1 = the first record written)
  std::uint64_t last = 0;
  std::uint64_t offset = 0;     // [bytes] where it begins in the damaged file
  std::uint64_t bytes = 0;      // its length
  std::string what;             // why: "its checksum does not match", "its frame is unreadable"
};

// What a journal held, as far as it could be read.
struct JournalRecovery {
  std::vector<std::string> records;   // every intact record, in the order written
  std::vector<JournalDamage> damage;  // what could not be read, in file order
  std::uint64_t torn_bytes = 0;       // an unfinished last frame, cut off the file
  std::filesystem::path kept_aside;   // the damaged file, kept whole; empty when nothing was damaged
};

// "record 190 at byte 10234 (its checksum does not match)", "records 12-14 at byte 880 (...)".
std::string describe(const JournalDamage& damage);

class Journal {
public:
  virtual ~Journal() = default;
  // Appends one record; with `sync`, returns only once it is on stable storage.
  virtual void append(std::string_view record, bool sync) = 0;
  // Every intact record, in the order written (recover()'s records).
  virtual std::vector<std::string> read() = 0;
  // Records dropped as torn by the last read().
  virtual std::size_t torn() const = 0;
  // Every intact record and what was damaged (the damaged file kept aside, the recovered one in its
  // place); throws JournalHeaderError for a file that is no journal.
  virtual JournalRecovery recover() {
    JournalRecovery r;
    r.records = read();
    r.torn_bytes = torn();
    return r;
  }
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

// The file's header is not a journal's: no restart can read it (a permanent fault).
class JournalHeaderError : public JournalError {
public:
  using JournalError::JournalError;
};

std::uint32_t crc32(std::string_view bytes);

// -- the format, for tests and the fuzz target --

std::string_view journal_header();
// One record's frame.
std::string journal_frame(std::uint64_t number, std::string_view record);
// Reads a whole journal file's bytes (`name` for messages); throws JournalHeaderError. torn_bytes says
// how much of the end is an unfinished frame; kept_aside stays empty.
JournalRecovery parse_journal(std::string_view bytes, const std::string& name);

} // namespace hemuro::storage
