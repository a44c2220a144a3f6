// Journals: what is appended is read back in order, across a reopen; a damaged record is found,
// named by number and offset, and skipped, and every record after it is kept (on the disk too: the
// damaged file is kept aside and the intact records written in its place); only an unfinished last
// frame is cut off; a header that is not a journal's is refused by name.

#include "storage/journal.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace hemuro::storage;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("hemuro_journal_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  return p;
}

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void put_byte(const fs::path& file, std::size_t at, char c) {
  std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(at));
  f.put(c);
}

// A journal of records "r1" ... "rN" (each a few bytes long), and the offset of each frame.
struct Written {
  fs::path dir, file;
  std::vector<std::size_t> offsets;
  std::vector<std::string> records;
};

Written write_records(const std::string& name, int n) {
  Written w;
  w.dir = scratch(name);
  auto j = file_journals(w.dir, {false})->open("a");
  std::size_t at = journal_header().size();
  for (int i = 1; i <= n; ++i) {
    w.records.push_back("record number " + std::to_string(i));
    w.offsets.push_back(at);
    at += journal_frame(i, w.records.back()).size();
    j->append(w.records.back(), false);
  }
  w.file = w.dir / "a.journal";
  return w;
}

std::vector<std::string> without(std::vector<std::string> v, std::size_t i) {
  v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
  return v;
}

// Damaging one byte of record `index` (0-based) at `within` bytes into its frame loses that record
// alone: it is named, the others come back, and both files hold every intact record.
void expect_only_record_lost(const Written& w, std::size_t index, std::size_t within) {
  const std::string original = bytes_of(w.file);
  put_byte(w.file, w.offsets[index] + within, static_cast<char>(original[w.offsets[index] + within] ^ 0x5a));
  const std::string damaged = bytes_of(w.file);
  auto j = file_journals(w.dir)->open("a");
  const JournalRecovery r = j->recover();
  EXPECT_EQ(r.records, without(w.records, index));
  ASSERT_EQ(r.damage.size(), 1u);
  EXPECT_EQ(r.damage[0].first, index + 1);
  EXPECT_EQ(r.damage[0].last, index + 1);
  EXPECT_EQ(r.damage[0].after, index);
  EXPECT_EQ(r.damage[0].offset, w.offsets[index]);
  EXPECT_EQ(r.torn_bytes, 0u);
  EXPECT_NE(describe(r.damage[0]).find("record " + std::to_string(index + 1) + " at byte " +
                                       std::to_string(w.offsets[index])),
            std::string::npos);
  // The damaged file is kept whole beside the recovered one.
  EXPECT_EQ(r.kept_aside, fs::path(w.file.string() + ".damaged-1"));
  EXPECT_EQ(bytes_of(r.kept_aside), damaged);
  EXPECT_EQ(parse_journal(bytes_of(r.kept_aside), "aside").records, without(w.records, index));
  // The recovered journal holds the intact records, reads clean, and takes appends.
  j->append("after", false);
  const JournalRecovery again = file_journals(w.dir)->open("a")->recover();
  auto expected = without(w.records, index);
  expected.push_back("after");
  EXPECT_EQ(again.records, expected);
  EXPECT_TRUE(again.damage.empty());
  EXPECT_TRUE(again.kept_aside.empty());
}

} // namespace

TEST(Journal, RecordsComeBackInOrderAfterTheProcessForgetsThem) {
  const auto dir = scratch("reopen");
  {
    auto store = file_journals(dir);
    auto j = store->open("CStation1.owner");
    j->append("first", false);
    j->append(std::string("with\0nul\nand newline", 20), true);
    j->append("", false);
  }
  auto j = file_journals(dir)->open("CStation1.owner");  // a new process would do this
  const auto records = j->read();
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0], "first");
  EXPECT_EQ(records[1], std::string("with\0nul\nand newline", 20));
  EXPECT_EQ(records[2], "");
  EXPECT_EQ(j->torn(), 0u);
}

TEST(Journal, ADamagedFirstRecordIsSkippedAndEveryLaterOneKept) {
  expect_only_record_lost(write_records("first", 5), 0, 24);
}

TEST(Journal, ADamagedMiddleRecordIsSkippedAndEveryLaterOneKept) {
  expect_only_record_lost(write_records("middle", 9), 4, 25);
}

TEST(Journal, ADamagedLastRecordIsNamedNotTakenForATornTail) {
  expect_only_record_lost(write_records("last", 6), 5, 22);
}

TEST(Journal, ADamagedChecksumOfARecordLosesThatRecordOnly) {
  const auto w = write_records("checksum", 4);
  expect_only_record_lost(w, 2, journal_frame(3, w.records[2]).size() - 1);
}

TEST(Journal, ADamagedLengthFieldIsSkippedByResynchronisingOnTheNextFrame) {
  const auto w = write_records("length", 7);
  for (int k = 0; k < 4; ++k) put_byte(w.file, w.offsets[3] + 12 + k, static_cast<char>(0xff));  // length 0xffffffff
  const JournalRecovery r = file_journals(w.dir)->open("a")->recover();
  EXPECT_EQ(r.records, without(w.records, 3));
  ASSERT_EQ(r.damage.size(), 1u);
  EXPECT_EQ(r.damage[0].first, 4u);
  EXPECT_EQ(r.damage[0].last, 4u);
  EXPECT_EQ(r.damage[0].offset, w.offsets[3]);
  EXPECT_EQ(r.damage[0].what, "its frame is unreadable");
}

TEST(Journal, AStretchOfGarbageSaysHowManyRecordsItHeld) {
  const auto w = write_records("garbage", 10);
  for (std::size_t at = w.offsets[2] + 3; at < w.offsets[6] + 5; ++at) put_byte(w.file, at, 'x');
  const JournalRecovery r = file_journals(w.dir)->open("a")->recover();
  EXPECT_EQ(r.records, (std::vector<std::string>{w.records[0], w.records[1], w.records[7], w.records[8], w.records[9]}));
  ASSERT_EQ(r.damage.size(), 1u);
  EXPECT_EQ(r.damage[0].first, 3u);
  EXPECT_EQ(r.damage[0].last, 7u);
  EXPECT_EQ(describe(r.damage[0]).substr(0, 12), "records 3-7 ");
}

TEST(Journal, TwoDamagedRecordsAreEachNamed) {
  const auto w = write_records("two", 8);
  put_byte(w.file, w.offsets[1] + 22, '#');
  put_byte(w.file, w.offsets[5] + 8, '#');  // in its header: its number
  const JournalRecovery r = file_journals(w.dir)->open("a")->recover();
  EXPECT_EQ(r.records.size(), 6u);
  ASSERT_EQ(r.damage.size(), 2u);
  EXPECT_EQ(r.damage[0].first, 2u);
  EXPECT_EQ(r.damage[1].first, 6u);
  EXPECT_EQ(r.damage[1].after, 4u);
}

TEST(Journal, ATornTailIsCutOffAndAppendingGoesOn) {
  for (const std::size_t cut : {3u, 30u}) {  // into the record, into the frame's header
    const auto dir = scratch("torn" + std::to_string(cut));
    auto store = file_journals(dir, {false});
    store->open("a")->append("kept", false);
    store->open("a")->append("torn away, a record long enough to cut into its frame", false);
    const fs::path file = dir / "a.journal";
    const auto full = fs::file_size(file);
    fs::resize_file(file, full - cut);
    auto j = file_journals(dir)->open("a");
    const JournalRecovery r = j->recover();
    EXPECT_EQ(r.records, std::vector<std::string>{"kept"});
    EXPECT_TRUE(r.damage.empty());
    EXPECT_GT(r.torn_bytes, 0u);
    EXPECT_TRUE(r.kept_aside.empty()) << "a torn tail holds no intact record: nothing to keep aside";
    EXPECT_EQ(j->torn(), 1u);
    j->append("after", false);
    EXPECT_EQ(j->read(), (std::vector<std::string>{"kept", "after"}));
    EXPECT_EQ(j->torn(), 0u);
  }
}

TEST(Journal, ADamagedJournalIsKeptAsideUnderAFreshNumber) {
  const auto w = write_records("aside", 3);
  put_byte(w.file, w.offsets[1] + 22, '#');
  EXPECT_EQ(file_journals(w.dir)->open("a")->recover().kept_aside.filename(), "a.journal.damaged-1");
  // Damaged again later: a second copy, the first left alone.
  auto j = file_journals(w.dir)->open("a");
  j->append("one more", false);
  const auto now = bytes_of(w.file);
  put_byte(w.file, now.size() - 2, '#');
  EXPECT_EQ(file_journals(w.dir)->open("a")->recover().kept_aside.filename(), "a.journal.damaged-2");
  EXPECT_TRUE(fs::exists(w.dir / "a.journal.damaged-1"));
}

TEST(Journal, AFileThatIsNotAJournalIsRefusedByName) {
  const auto dir = scratch("garbage-file");
  fs::create_directories(dir);
  std::ofstream(dir / "a.journal") << "certainly not a journal";
  try {
    file_journals(dir)->open("a")->read();
    FAIL() << "garbage must be refused";
  } catch (const JournalHeaderError& e) {
    EXPECT_NE(std::string{e.what()}.find("a.journal: not a hemuro journal"), std::string::npos) << e.what();
  }
}

TEST(Journal, ADamagedHeaderIsAHeaderError) {
  const auto w = write_records("header", 3);
  put_byte(w.file, 2, 'X');
  EXPECT_THROW(file_journals(w.dir)->open("a")->recover(), JournalHeaderError);
  EXPECT_EQ(fs::file_size(w.file), journal_header().size() + 3 * journal_frame(1, w.records[0]).size())
    << "nothing is cut off a journal whose header cannot be read";
}

TEST(Journal, AJournalOfTheOlderFormatIsRefusedAsSuch) {
  const auto dir = scratch("older");
  fs::create_directories(dir);
  std::ofstream(dir / "a.journal") << "hemuro journal 1\n";
  try {
    file_journals(dir)->open("a")->read();
    FAIL();
  } catch (const JournalHeaderError& e) {
    EXPECT_NE(std::string{e.what()}.find("format 1"), std::string::npos) << e.what();
  }
}

TEST(Journal, AHeaderWhoseWriteWasCutShortStartsAfresh) {
  const auto dir = scratch("short-header");
  fs::create_directories(dir);
  std::ofstream(dir / "a.journal") << std::string{journal_header().substr(0, 7)};
  auto j = file_journals(dir)->open("a");
  EXPECT_TRUE(j->read().empty());
  j->append("x", false);
  EXPECT_EQ(file_journals(dir)->open("a")->read(), std::vector<std::string>{"x"});
}

TEST(Journal, NamesBecomeOneSafeFileName) {
  const auto dir = scratch("names");
  file_journals(dir)->open("../../etc/passwd")->append("x", false);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().parent_path(), dir);
  }
  EXPECT_EQ(files, 1u);
}

TEST(Journal, MemoryJournalsKeepRecordsPerName) {
  auto store = memory_journals();
  store->open("a")->append("1", true);
  store->open("b")->append("2", true);
  EXPECT_EQ(store->open("a")->read(), std::vector<std::string>{"1"});
  EXPECT_EQ(store->open("b")->read(), std::vector<std::string>{"2"});
  EXPECT_TRUE(store->open("a")->recover().damage.empty());
}

TEST(Journal, Crc32MatchesTheStandardCheckValue) { EXPECT_EQ(crc32("123456789"), 0xcbf43926u); }
