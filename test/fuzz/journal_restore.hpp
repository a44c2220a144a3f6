#pragma once
// The property that the journal fuzz target (fuzz_journal) and its unit test (JournalRestore.*) check:
// an owner's journal, however damaged, is read and its book restored without a crash, and no mission
// that may be running is offered again (it is asked of its robot instead): none whose last readable
// fact says it runs (started, in_doubt), none whose last fact named a robot (awarded, assigned) when a
// single record was lost after it, and none that ended. A reference journal of six missions in every
// phase (built by a book, as an owner would) is what the edits damage.

#include "planning/book_fact.hpp"
#include "planning/mission_book.hpp"
#include "storage/journal.hpp"

#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace hemuro::fuzz {

struct ReferenceJournal {
  std::string bytes;                               // the file
  std::vector<planning::MissionSpec> known;        // the scenario's missions
};

inline planning::MissionSpec reference_spec(const std::string& id) {
  planning::MissionSpec s;
  s.offer.mission = id;
  s.offer.task = "inspectPlace";
  s.offer.goals = {{"B", {10, 0, 0}}};
  s.offer.deadline = 50.0;
  return s;
}

inline ReferenceJournal reference_journal() {
  using namespace planning;
  ReferenceJournal ref;
  MissionBook book{"Owner", BookSettings{}, make_allocator("contract_net")};
  std::vector<BookFact> facts;
  auto keep = [&](const Actions& actions) {
    for (const auto& a : actions)
      if (const auto* r = std::get_if<Record>(&a)) facts.push_back(r->fact);
  };
  const std::vector<std::string> ids{"M1", "M2", "M3", "M4", "M5", "M6"};
  for (const auto& id : ids) {
    ref.known.push_back(reference_spec(id));
    keep(std::get<Actions>(book.submit(ref.known.back(), 0.0)));
  }
  keep(book.on_timer({TimerKind::announce, 0.0, {}, 0, 0}, 0.0));
  const std::vector<Candidate> robots{{"A", Category::ugv, "fake"}, {"B", Category::ugv, "fake"},
                                      {"C", Category::ugv, "fake"}, {"D", Category::ugv, "fake"}};
  keep(book.on_candidates(1, robots, 0.0));
  // M1 to A, M2 to B, M3 to C, M6 to D: each bids only for its own.
  const std::map<std::string, std::string> bidder{{"M1", "A"}, {"M2", "B"}, {"M3", "C"}, {"M6", "D"}};
  for (const auto& [id, robot] : bidder) keep(book.on_proposal({id, 1, robot, 1.0, 1.0, 1.0}, 0.5));
  keep(book.on_timer({TimerKind::close_round, 5.0, {}, 0, 1}, 5.0));  // M4, M5: no bid, waiting
  keep(book.on_confirm("M1", 1, "A", 1.0, 6.0));
  keep(book.on_done("M1", 1, "A", 3.0, 9.0));                 // M1 completed
  keep(book.on_confirm("M2", 1, "B", 1.0, 6.0));              // M2 executing on B
  keep(book.on_confirm("M6", 1, "D", 1.0, 6.0));
  keep(book.on_failure("M6", 1, "D", FailureReason::stuck, "stuck", 8.0));  // M6 waiting again
  // M3: awarded to C, awaiting its confirmation.
  ref.bytes = std::string{storage::journal_header()};
  for (std::size_t i = 0; i < facts.size(); ++i) ref.bytes += storage::journal_frame(i + 1, planning::encode(facts[i]));
  return ref;
}

// What went wrong, or nothing.
inline std::optional<std::string> check_restore(std::string_view bytes, const ReferenceJournal& ref) {
  using namespace planning;
  storage::JournalRecovery read;
  try {
    read = storage::parse_journal(bytes, "fuzz.journal");
  } catch (const storage::JournalHeaderError&) {
    return std::nullopt;  // a permanent fault: the supervisor escalates, nothing is restored
  }
  std::vector<BookFact> facts;
  std::vector<JournalGap> gaps;
  auto damage = read.damage.begin();
  for (std::size_t i = 0; i <= read.records.size(); ++i) {
    for (; damage != read.damage.end() && damage->after == i; ++damage)
      gaps.push_back({facts.size(), damage->first, damage->last, {}});
    if (i == read.records.size()) break;
    auto f = decode(read.records[i]);
    if (auto* fact = std::get_if<BookFact>(&f)) facts.push_back(std::move(*fact));
    else gaps.push_back({facts.size(), i + 1, i + 1, {}});
  }
  // What the readable facts say each mission may be doing.
  std::map<std::string, std::size_t> last;
  for (std::size_t i = 0; i < facts.size(); ++i) last[facts[i].mission] = i;
  std::set<std::string> must_not_offer;
  for (const auto& [id, i] : last) {
    using K = BookFact::Kind;
    const BookFact& f = facts[i];
    const bool runs = f.kind == K::started || f.kind == K::in_doubt;
    const bool ended = f.kind == K::completed || f.kind == K::failed || f.kind == K::cancelled;
    std::size_t lost_after = 0;
    for (const auto& g : gaps)
      if (g.after > i) lost_after += g.last - g.first + 1;
    const bool named = f.kind == K::awarded || (f.kind == K::offered && !f.robot.empty());
    if (runs || ended || (named && lost_after == 1)) must_not_offer.insert(id);
  }
  MissionBook book{"Owner", BookSettings{}, make_allocator("contract_net")};
  const double now = 20.0;
  Actions out = book.restore(facts, now, gaps, ref.known);
  for (const auto& a : book.on_timer({TimerKind::announce, now, {}, 0, 0}, now)) out.push_back(a);
  for (const auto& a : out) {
    if (const auto* find = std::get_if<FindCandidates>(&a))
      for (const auto& r : find->requests)
        if (must_not_offer.count(r.mission)) return "mission " + r.mission + " was offered again though it may run or has ended";
    if (const auto* call = std::get_if<SendCall>(&a))
      if (must_not_offer.count(call->mission)) return "mission " + call->mission + " was called again";
  }
  return std::nullopt;
}

} // namespace hemuro::fuzz
