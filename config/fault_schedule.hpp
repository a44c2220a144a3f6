#pragma once
// Fault schedules: what to break, when, in a run (protocols/faults.hpp tells
// how each fault is carried out). From a scenario's `faults:` list, from the
// command line (`--fault 'crash Thor at 120'`), or drawn at random for a chaos
// campaign; deterministic either way.
//
//   crash TARGET at T          the target throws, as a bug would; its supervisor restarts it
//   kill TARGET at T           the target is killed outright
//   crash-owner AGENT at T     the same for AGENT's mission owner (kill-owner likewise)
//   mute ROBOT at T [for D]    the robot's agent stops answering anyone (for good without D)
//   stall ROBOT at T for D     the robot's body cannot move for D seconds
//   drain ROBOT at T by P      the robot's battery suddenly loses P %
// TARGET: a robot (its agent), ROBOT/executor | /bidder | /battery | /reporter, a station,
// STATION/SPOT, directory, logger. Times in simulated seconds.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hemuro::config {

struct FaultSpec {
  enum class Kind : std::uint8_t { crash, kill, mute, stall, drain };
  Kind kind = Kind::crash;
  std::string target;     // as the history names it ("Thor", "Thor/executor", "CStation1/owner", ...)
  double at = 0.0;        // [s]
  double duration = 0.0;  // [s] mute (0: for good), stall
  double amount = 0.0;    // [%] drain
};

std::string_view to_string(FaultSpec::Kind kind);

// The text that parses back to the same fault (for replay commands).
std::string describe(const FaultSpec& fault);

// The fault, or what is wrong with the text.
std::variant<FaultSpec, std::string> parse_fault(std::string_view text);

struct LinkFaultSpec {
  double drop = 0.0;       // probability
  double delay = 0.0;      // [s] uniform in [0, delay]
  double duplicate = 0.0;  // probability
  double reorder = 0.0;    // probability
  bool any() const { return drop > 0 || delay > 0 || duplicate > 0 || reorder > 0; }
};

struct FaultSchedule {
  std::vector<FaultSpec> faults;   // in the order given (applied by time)
  LinkFaultSpec link;
};

// What a scenario offers to break, by kind.
struct FaultTargets {
  std::vector<std::string> robots;
  std::vector<std::string> stations;
  std::vector<std::string> spots;    // "Station/Spot"
  std::vector<std::string> owners;   // the owning agents
};

// Why `fault` names nothing of this scenario, if it does not.
std::optional<std::string> check_target(const FaultSpec& fault, const FaultTargets& targets);

struct ChaosOptions {
  int max_faults = 4;         // 1 to this many faults per schedule
  double horizon = 400.0;     // [s] faults fall in [1, horizon]
  double link_faults = 0.3;   // probability that a schedule also has link faults
};

// A schedule drawn from `seed` alone: the same seed, the same schedule.
FaultSchedule random_schedule(std::uint64_t seed, const FaultTargets& targets, const ChaosOptions& options = {});

} // namespace hemuro::config
