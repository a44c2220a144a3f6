#pragma once
// What the logger learns about a run, kept for the outputs (missions.csv,
// summary.json) and the progress bar. Written by the logger actor only; read
// by the runtime while (under the lock) and after the run.

#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace hemuro::actors {

struct MissionRow {
  std::string id;
  std::string task;
  std::string owner;
  std::string executor;          // the last one allocated
  double offered = -1.0;         // [s] first offer; -1 = never
  double allocated = -1.0;       // [s] last allocation
  double started = -1.0;         // [s] last start
  double finished = -1.0;        // [s] completion or final failure
  double deadline = 0.0;         // [s] relative
  double estimated = 0.0;        // [s] the executor's estimate at the last allocation
  double actual = -1.0;          // [s] execution time of the completing run
  std::string status = "Pending";// Pending, Allocating, Executing, Complete, Failed
  int reallocations = 0;
  std::vector<std::string> reasons;  // one per reallocation, in order
  std::uint32_t auctions = 0;    // how many times it was offered
};

struct RunRecord {
  mutable std::mutex mutex;
  std::condition_variable changed;

  std::map<std::string, MissionRow> missions;  // by id
  std::size_t expected = 0;                    // missions the scenario declares
  std::size_t completed = 0;
  std::size_t failed = 0;
  double first_offer = -1.0;                   // [s]
  double last_terminal = 0.0;                  // [s] when the last mission completed or failed
  std::map<std::string, std::uint64_t> reallocations_by_reason;
  std::uint64_t charging_requests = 0;
  std::uint64_t charging_granted = 0;
  std::uint64_t charging_completed = 0;
  std::uint64_t charging_aborted = 0;
  std::uint64_t charging_no_offer = 0;
  std::uint64_t log_lines = 0;
  double sim_time = 0.0;                       // [s] latest time the logger saw

  bool all_terminal() const { return expected > 0 && completed + failed >= expected; }
};

} // namespace hemuro::actors
