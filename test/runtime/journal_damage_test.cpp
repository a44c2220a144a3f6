// Whole runs in which a mission owner's or a robot's journal is damaged while the actor is down (after a
// crash, before its supervisor restarts it), in each way a disk damages a file: a byte of the first, a
// middle and the last record, a length field, a cut tail, the header. Each shows: the damaged record
// named in events.log with its number and offset, every other record kept on the disk (the damaged file
// kept aside whole, the intact records in its place) and replayed, no mission run twice, the invariants
// holding; and for the header, one clear escalation (no restart loop: the run ends at once, saying why).

#include "history/live_feed.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "storage/journal.hpp"
#include "run_files.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

using namespace hemuro;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

namespace {

const std::string source = HEMURO_SOURCE_DIR;

const runtime::PreparedRun& empty_32() {
  static const auto run = runtime::prepare_run(source + "/scenarios/empty_32.yaml");
  return run;
}

enum class Damage { first_record, middle_record, last_record, length_field, cut_tail, header };

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Where each frame of a journal file begins.
std::vector<std::size_t> frame_offsets(const std::string& bytes) {
  std::vector<std::size_t> out;
  std::size_t at = storage::journal_header().size();
  while (at + 20 <= bytes.size()) {
    out.push_back(at);
    std::uint32_t length = 0;
    for (int i = 0; i < 4; ++i) length |= std::uint32_t{static_cast<unsigned char>(bytes[at + 12 + i])} << (8 * i);
    at += 24 + length;
  }
  return out;
}

struct Damaged {
  runtime::RunResult result;
  fs::path journal;                      // the damaged journal's file
  std::vector<std::string> before;       // its records when it was damaged
  std::size_t record = 0;                // which (0-based) was damaged
  std::size_t offset = 0;                // where that record's frame began
  std::string log;                       // events.log
};

// Runs empty_32 with `crash` (of the actor whose history name is `down`), and damages `journal` as soon
// as the actor is down, before its restart.
Damaged run_damaging(const std::string& name, const std::string& crash, const std::string& down,
                     const std::string& journal, Damage how) {
  Damaged d;
  const fs::path out = test::scratch("journal_damage", name);
  d.journal = out / "journal" / journal;
  runtime::RunOptions o;
  o.out_dir = out;
  o.journal_sync = false;
  auto f = config::parse_fault(crash);
  o.faults.faults.push_back(std::get<config::FaultSpec>(f));
  auto feed = std::make_shared<history::LiveFeed>();
  o.live_feed = feed;
  bool damaged = false;
  o.drive.between_steps = [&] {
    std::vector<history::FedEvent> events;
    feed->take(events, 1 << 16, std::chrono::milliseconds(0));
    for (const auto& fed : events) {
      if (damaged || fed.event.kind != history::Kind::actor_down || fed.event.name != down) continue;
      damaged = true;
      std::string bytes = bytes_of(d.journal);
      d.before = storage::parse_journal(bytes, "before").records;
      const auto offsets = frame_offsets(bytes);
      ASSERT_GE(offsets.size(), 3u);
      switch (how) {
        case Damage::first_record: d.record = 0; break;
        case Damage::middle_record:
        case Damage::length_field: d.record = offsets.size() / 2; break;
        case Damage::last_record:
        case Damage::cut_tail: d.record = offsets.size() - 1; break;
        case Damage::header: break;
      }
      d.offset = offsets[d.record];
      if (how == Damage::length_field)
        for (int i = 0; i < 4; ++i) bytes[d.offset + 12 + i] = static_cast<char>(0xff);
      else if (how == Damage::cut_tail) bytes.resize(bytes.size() - 3);
      else if (how == Damage::header) bytes[3] = 'X';
      else bytes[d.offset + 21] = static_cast<char>(bytes[d.offset + 21] ^ 0x20);
      std::ofstream(d.journal, std::ios::binary | std::ios::trunc) << bytes;
    }
  };
  d.result = runtime::run_scenario(empty_32(), o);
  EXPECT_TRUE(damaged) << down << " never went down";
  d.log = test::read(out / "events.log");
  return d;
}

std::string violations(const runtime::RunResult& r) {
  std::string out;
  for (const auto& v : r.summary.verdict.violations) out += v.invariant + ": " + v.detail + "\n";
  return out;
}

// Every mission ended once, completed by one execution, none begun again after it.
void no_mission_ran_twice(const runtime::RunResult& r) {
  std::map<std::string, int> completed_runs;
  std::map<std::string, double> completed_at;
  for (const auto& e : r.history)
    if (e.kind == history::Kind::mission_completed) completed_at.emplace(e.mission, e.time);
  for (const auto& e : r.history) {
    if (e.kind == history::Kind::execution_ended && e.ok && !e.owner.empty()) ++completed_runs[e.mission];
    if (e.kind == history::Kind::execution_began && !e.owner.empty() && completed_at.count(e.mission))
      EXPECT_LE(e.time, completed_at[e.mission]) << e.mission << " began again on " << e.robot << " after it completed";
  }
  for (const auto& [mission, n] : completed_runs) EXPECT_EQ(n, 1) << mission << " ran to its end " << n << " times";
  EXPECT_EQ(r.summary.missions_completed, r.summary.missions_declared);
  EXPECT_EQ(r.summary.end_reason, "all_missions_done");
  EXPECT_TRUE(r.summary.verdict.ok()) << violations(r);
}

std::vector<std::string> without(std::vector<std::string> v, std::size_t i) {
  v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
  return v;
}

// The damaged record named; the damaged file kept whole aside; the intact records first in the recovered
// journal, in order (the restarted actor appended after them).
void damaged_record_named_and_the_others_kept(const Damaged& d) {
  const std::string named = "record " + std::to_string(d.record + 1) + " at byte " + std::to_string(d.offset);
  EXPECT_THAT(d.log, HasSubstr(named)) << "the damaged record is named in events.log";
  const fs::path aside = d.journal.string() + ".damaged-1";
  ASSERT_TRUE(fs::exists(aside));
  const auto kept = without(d.before, d.record);
  EXPECT_EQ(storage::parse_journal(bytes_of(aside), "aside").records, kept) << "the damaged file, kept whole";
  const auto now = storage::parse_journal(bytes_of(d.journal), "recovered").records;
  ASSERT_GE(now.size(), kept.size());
  EXPECT_EQ(std::vector<std::string>(now.begin(), now.begin() + static_cast<std::ptrdiff_t>(kept.size())), kept)
    << "every intact record is in the recovered journal, in order";
}

// The actors whose journals are damaged, crashed mid-run.
struct Actor {
  std::string tag, crash, down, journal;
};
const Actor owner{"owner", "crash CStation1/owner at 150", "CStation1/owner", "CStation1%2fowner.journal"};
const Actor robot{"robot", "crash Robo0 at 150", "Robo0", "Robo0.robot.journal"};

Damaged damage(const Actor& a, Damage how, const std::string& name) {
  return run_damaging(a.tag + "_" + name, a.crash, a.down, a.journal, how);
}

// A damaged record: named, the others kept and replayed, no mission run twice, the invariants hold.
Damaged recovers(const Actor& a, Damage how, const std::string& name) {
  Damaged d = damage(a, how, name);
  damaged_record_named_and_the_others_kept(d);
  no_mission_ran_twice(d.result);
  return d;
}

// A cut tail: cut off, nothing kept aside (it held no intact record), everything else replayed.
Damaged cut_off(const Actor& a) {
  Damaged d = damage(a, Damage::cut_tail, "tail");
  EXPECT_THAT(d.log, HasSubstr("last record was torn"));
  EXPECT_FALSE(fs::exists(d.journal.string() + ".damaged-1")) << "a torn tail holds no intact record to keep";
  const auto now = storage::parse_journal(bytes_of(d.journal), "recovered").records;
  const auto kept = without(d.before, d.record);
  EXPECT_EQ(std::vector<std::string>(now.begin(), now.begin() + static_cast<std::ptrdiff_t>(std::min(kept.size(), now.size()))),
            kept);
  no_mission_ran_twice(d.result);
  return d;
}

// An unreadable header: one clear escalation, the run ends at once saying why, no restart loop.
void escalates_once(const Actor& a) {
  const Damaged d = damage(a, Damage::header, "header");
  const auto& s = d.result.summary;
  EXPECT_EQ(s.end_reason, "supervision_gave_up");
  EXPECT_THAT(s.end_detail, HasSubstr("permanent fault"));
  EXPECT_THAT(s.end_detail, HasSubstr("not a hemuro journal"));
  std::size_t restarts = 0, said = 0;
  for (const auto& e : d.result.history) restarts += e.kind == history::Kind::actor_restarted && e.name == a.down;
  for (std::size_t at = 0; (at = d.log.find("a restart cannot mend it", at)) != std::string::npos; ++at) ++said;
  EXPECT_EQ(restarts, 1u) << "started once on the damaged journal, never again";
  EXPECT_EQ(said, 1u) << "one clear message";
  EXPECT_LT(s.sim_end_s, 160.0) << "the run ends at once, not at max_time";
  EXPECT_EQ(bytes_of(d.journal).substr(0, 3), "hem") << "a file that cannot be read is left as it is";
}

} // namespace

TEST(OwnerJournalDamage, AByteInTheFirstRecord) {
  const auto d = recovers(owner, Damage::first_record, "first");
  EXPECT_THAT(d.log, HasSubstr("record 1 at byte 17 (its checksum does not match) is damaged"));
  EXPECT_THAT(d.log, HasSubstr("M01's submission was in a damaged record: booked again as the scenario declares it"));
}

TEST(OwnerJournalDamage, AByteInAMiddleRecord) { recovers(owner, Damage::middle_record, "middle"); }
TEST(OwnerJournalDamage, AByteInTheLastRecord) { recovers(owner, Damage::last_record, "last"); }

TEST(OwnerJournalDamage, ALengthField) {
  EXPECT_THAT(recovers(owner, Damage::length_field, "length").log, HasSubstr("its frame is unreadable"));
}

TEST(OwnerJournalDamage, ACutTailIsCutOffAndNothingElse) { cut_off(owner); }
TEST(OwnerJournalDamage, AnUnreadableHeaderEscalatesOnceInsteadOfCrashLooping) { escalates_once(owner); }

TEST(RobotJournalDamage, AByteInTheFirstRecord) { recovers(robot, Damage::first_record, "first"); }
TEST(RobotJournalDamage, AByteInAMiddleRecord) { recovers(robot, Damage::middle_record, "middle"); }
TEST(RobotJournalDamage, AByteInTheLastRecord) { recovers(robot, Damage::last_record, "last"); }
TEST(RobotJournalDamage, ALengthField) { recovers(robot, Damage::length_field, "length"); }
TEST(RobotJournalDamage, ACutTailIsCutOffAndNothingElse) { cut_off(robot); }
TEST(RobotJournalDamage, AnUnreadableHeaderEscalatesOnceInsteadOfCrashLooping) { escalates_once(robot); }
