#pragma once
// What a mission owner's book records of each mission: one fact per
// transition, in order. Journaled (storage/journal.hpp), the facts let a
// restarted owner rebuild its book; traced, they are the mission lifecycle of
// the run's history. A fact encodes to one line of text and back.

#include "planning/mission.hpp"

#include <string>
#include <string_view>
#include <variant>

namespace hemuro::planning {

struct BookFact {
  enum class Kind : std::uint8_t {
    submitted,   // spec: a mission the owner now holds
    offered,     // auction: a call for proposals went out
    awarded,     // auction, robot, value = price: the award went out (not needed to recover)
    started,     // auction, robot, value = estimate [s], begin_by: the robot confirmed and is told to start
    reallocated, // auction, robot, reason (FailureReason), detail: taken from its executor, to be offered again
    completed,   // auction, robot, value = execution time [s]
    failed,      // reason (absolute_deadline | retry_limit), detail: given up
    cancelled,   // detail: withdrawn by whoever submitted it
    in_doubt,    // auction, robot: after a damaged journal record, the robot may run it: asked how it stands
  };

  Kind kind = Kind::submitted;
  double time = 0.0;          // [s] simulated
  std::string mission;
  std::uint32_t auction = 0;
  std::string robot;
  std::string reason;
  std::string detail;
  double value = 0.0;
  double begin_by = 0.0;      // started only: [s] the robot begins it by then (after what it holds before)
  MissionSpec spec;           // submitted only

  // Facts that must reach stable storage before the owner acts on them: a
  // start (or a restart could offer it again while it runs) and every end.
  bool must_sync() const;
};

std::string_view to_string(BookFact::Kind kind);

std::string encode(const BookFact& fact);
// The fact, or why the line is not one.
std::variant<BookFact, std::string> decode(std::string_view line);

} // namespace hemuro::planning
