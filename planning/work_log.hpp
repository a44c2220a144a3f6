#pragma once
// What a robot agent journals of its work, so that a restarted agent knows
// which mission it was running and which outcomes its owners have not yet
// acknowledged (it reports those again until they are).

#include "planning/mission.hpp"

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hemuro::planning {

struct WorkRecord {
  enum class Kind : std::uint8_t {
    running,       // mission, auction, owner: started on this robot
    ended,         // mission, auction, owner, ok, reason, detail, execution_time: the outcome to report
    acknowledged   // mission, auction: the owner booked the outcome
  };
  Kind kind = Kind::running;
  std::string mission;
  std::uint32_t auction = 0;
  std::string owner;
  bool ok = false;
  FailureReason reason = FailureReason::failure;
  std::string detail{};
  double execution_time = 0.0;  // [s]

  // An outcome must survive a power loss: the owner waits for it.
  bool must_sync() const { return kind == Kind::ended; }
};

std::string encode(const WorkRecord& record);
std::variant<WorkRecord, std::string> decode_work(std::string_view line);

struct WorkState {
  std::vector<WorkRecord> unacknowledged;  // ended records whose owner has not acknowledged them
  std::vector<WorkRecord> interrupted;     // running records that never ended: lost with the old agent
  std::vector<WorkRecord> acknowledged;    // outcomes their owners booked (a restored owner may ask again)
};

WorkState replay(const std::vector<WorkRecord>& records);

// After a damaged stretch of the journal that lay before records[position]: the missions still open
// (interrupted, or not acknowledged) whose last record comes before it, whose end or acknowledgement it
// may have held.
std::vector<std::string> open_before(const std::vector<WorkRecord>& records, std::size_t position);

} // namespace hemuro::planning
