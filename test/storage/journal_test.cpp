// Journals: what is appended is read back in order, across a reopen; a torn
// or corrupt tail is cut off; garbage is refused by name.

#include "storage/journal.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

using namespace hemuro::storage;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("hemuro_journal_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(p);
  return p;
}

std::uintmax_t size_of(const fs::path& folder) {
  for (const auto& e : fs::directory_iterator(folder)) return fs::file_size(e.path());
  return 0;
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

TEST(Journal, ATornTailIsCutOffAndAppendingGoesOn) {
  const auto dir = scratch("torn");
  auto store = file_journals(dir, {false});
  store->open("a")->append("kept", false);
  store->open("a")->append("torn away", false);
  const fs::path file = dir / "a.journal";
  fs::resize_file(file, fs::file_size(file) - 3);
  auto j = file_journals(dir)->open("a");
  EXPECT_EQ(j->read(), std::vector<std::string>{"kept"});
  EXPECT_EQ(j->torn(), 1u);
  j->append("after", false);
  EXPECT_EQ(j->read(), (std::vector<std::string>{"kept", "after"}));
  EXPECT_EQ(j->torn(), 0u);
}

TEST(Journal, ACorruptRecordEndsTheReadablePart) {
  const auto dir = scratch("corrupt");
  auto store = file_journals(dir, {false});
  auto j = store->open("a");
  j->append("one", false);
  j->append("two", false);
  const fs::path file = dir / "a.journal";
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-1, std::ios::end);
    f.put('X');
  }
  EXPECT_EQ(j->read(), std::vector<std::string>{"one"});
  EXPECT_GT(size_of(dir), 0u);
}

TEST(Journal, AFileThatIsNotAJournalIsRefusedByName) {
  const auto dir = scratch("garbage");
  fs::create_directories(dir);
  std::ofstream(dir / "a.journal") << "certainly not a journal";
  try {
    file_journals(dir)->open("a")->read();
    FAIL() << "garbage must be refused";
  } catch (const JournalError& e) {
    EXPECT_NE(std::string{e.what()}.find("a.journal: not a hemuro journal"), std::string::npos) << e.what();
  }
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
}

TEST(Journal, Crc32MatchesTheStandardCheckValue) { EXPECT_EQ(crc32("123456789"), 0xcbf43926u); }
