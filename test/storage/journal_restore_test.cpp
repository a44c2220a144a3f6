// An owner's journal damaged at every byte in turn, and cut at every length: read and restored without
// a crash, and no mission that may be running offered again (test/fuzz/journal_restore.hpp, the
// property the journal fuzz target checks on random damage).

#include "test/fuzz/journal_restore.hpp"

#include <gtest/gtest.h>

using namespace hemuro;

TEST(JournalRestore, EveryDamagedByteLosesNoRunningMission) {
  const auto ref = fuzz::reference_journal();
  ASSERT_GT(ref.bytes.size(), 1000u);
  for (std::size_t at = 0; at < ref.bytes.size(); ++at) {
    std::string bytes = ref.bytes;
    bytes[at] = static_cast<char>(bytes[at] ^ 0x5a);
    const auto wrong = fuzz::check_restore(bytes, ref);
    ASSERT_FALSE(wrong) << "byte " << at << ": " << *wrong;
  }
}

TEST(JournalRestore, EveryCutLosesNoRunningMission) {
  const auto ref = fuzz::reference_journal();
  for (std::size_t size = 0; size < ref.bytes.size(); ++size) {
    const auto wrong = fuzz::check_restore(std::string_view{ref.bytes}.substr(0, size), ref);
    ASSERT_FALSE(wrong) << "cut at " << size << ": " << *wrong;
  }
}

TEST(JournalRestore, TheUndamagedJournalRestoresEveryPhase) {
  const auto ref = fuzz::reference_journal();
  const auto read = storage::parse_journal(ref.bytes, "reference");
  EXPECT_TRUE(read.damage.empty());
  EXPECT_FALSE(fuzz::check_restore(ref.bytes, ref));
}
