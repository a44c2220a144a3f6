#pragma once
// What a history says about each mission (missions.csv) and about the run
// (the counts of summary.json).

#include "history/event.hpp"

#include <map>
#include <string>
#include <vector>

namespace hemuro::history {

struct MissionRow {
  std::string id;
  std::string task;
  std::string owner;
  std::string executor;          // the last one started (or the one that completed it)
  double offered = -1.0;         // [s] first offer; -1 = never
  double allocated = -1.0;       // [s] last start
  double started = -1.0;         // [s] last start
  double finished = -1.0;        // [s] completion, failure or cancellation
  double deadline = 0.0;         // [s] relative
  double estimated = 0.0;        // [s] the executor's estimate at the last start
  double actual = -1.0;          // [s] execution time of the completing run
  std::string status = "Pending";// Pending, Allocating, Executing, Complete, Failed, Cancelled
  int reallocations = 0;
  std::vector<std::string> reasons;  // one per reallocation, in order; then gave_up:<reason>
  std::uint32_t auctions = 0;    // how many times it was offered
  std::string open_reason;       // still open when the run stopped: why ("" otherwise)
};

// One row per mission booked, by id.
std::vector<MissionRow> mission_rows(const History& history);

struct RunCounts {
  std::size_t booked = 0;
  std::size_t offered = 0;
  std::size_t completed = 0;
  std::size_t failed = 0;
  std::size_t cancelled = 0;
  std::size_t open = 0;          // reported open by a live owner at the stop
  std::size_t lost = 0;          // never ended, and no owner held them at the stop
  std::map<std::string, std::uint64_t> reallocations_by_reason;
  std::uint64_t charging_requests = 0;
  std::uint64_t charging_granted = 0;
  std::uint64_t charging_completed = 0;
  std::uint64_t charging_aborted = 0;
  std::uint64_t charging_no_offer = 0;
  std::uint64_t restarts = 0;    // actors restarted by their supervisors
  double makespan = 0.0;         // [s] when the last mission ended
};

RunCounts count(const History& history);

} // namespace hemuro::history
