#pragma once
// A scenario as read from its YAML file (schema: docs/scenario-format.md):
// the world, named positions, robot models and instances, charging stations,
// missions and the protocol parameters. All times are simulated seconds.

#include "config/config_error.hpp"
#include "config/fault_schedule.hpp"
#include "config/parameters.hpp"
#include "config/reference_results.hpp"
#include "planning/charging.hpp"
#include "planning/robot_model.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hemuro::config {

// A position given by name (resolved against the scenario's and the world's
// named positions) or by coordinates. `entry` and `line` locate it for errors.
struct PositionRef {
  std::string name;                       // "" when given as coordinates
  planning::Position value;               // resolved world position [m]
  bool resolved = false;
  std::string entry;                      // e.g. "missions[3].goals[1]"
  int line = 0;
};

struct WorldSpec {
  std::string kind = "empty";             // "empty" (kinematic, no geometry) or "sdf"
  std::string file;                       // sdf: the world file, resolved against the scenario file
  std::vector<std::string> model_paths;   // sdf: where model:// URIs are looked up
  std::string waypoints;                  // sdf: named positions file ("" = beside the world file)
  std::string backend;                    // "kinematic" | "bullet" | "ros" ("" = kinematic for empty, bullet for sdf)
};

struct RobotSpec {
  std::string name;
  std::string model;                      // a model name of Scenario::models
  PositionRef start;
  double yaw = 0.0;                       // [rad]
  double battery = 100.0;                 // [%] at start
  std::optional<PositionRef> base;        // where goToBasis returns; default: the start
};

struct SpotDecl {
  planning::SpotSpec spec;                // spec.position is set by resolve_positions
  std::optional<PositionRef> at;          // an explicit position, or else:
  planning::Position offset;              // relative to the station [m]
};

struct StationSpec {
  std::string name;
  PositionRef position;
  double fixed_cost = 0.0;                // added to every spot offer
  std::vector<SpotDecl> spots;
};

struct MissionSpec {
  std::string id;                         // unique, e.g. "M01"
  std::string task;                       // decomposable task name
  std::vector<PositionRef> goals;
  double deadline = 0.0;                  // [s] relative, counted from the start of execution
  double offer_at = 0.0;                  // [s] when the owner first offers it
  std::string owner;                      // agent that offers it (a station or a robot)
  std::vector<planning::Category> categories; // filter; empty: any
  std::vector<std::string> models;        // filter; empty: any
  std::string assign;                     // "" = auction; else the robot it is given to directly (addTask)
  bool emergency = false;                 // with assign: addEmergency, pre-empting the robot's mission
  double expires_at = 0.0;                // [s] absolute; 0 = never: the owner gives up after it
  std::string entry;                      // where it was declared, for errors
  int line = 0;
};

struct AuctionParams {
  double bid_window = 5.0;                // [s] proposals accepted for this long after a call
  double award_window = 2.0;              // [s] for the winner to confirm
  double reoffer_interval = 5.0;          // [s] before a mission without bids is offered again
  double alpha = 0.5;                     // energy weight in the price
  std::string allocator = "joint";        // planning::make_allocator name
  double aging = 0.1;                     // joint: price units per second a mission has waited
  double scarcity = 1.0;                  // joint: planning::AllocatorOptions::scarcity
  int max_reallocations = 20;             // then the mission is failed
  double watchdog_grace = 10.0;           // [s] past the relative deadline before the owner gives up on an executor
  double expires_after = 0.0;             // [s] absolute deadline of every mission, from its offer time; 0 = none
  double bid_latency_min = 0.001;         // [s] each proposal is delayed uniformly in [min, max] (seeded)
  double bid_latency_max = 0.05;
  double battery_reserve = 0.0;           // [%] robots bid only if energy + reserve <= battery
  // Call the k best candidates (directory's ranking); 0: every robot. A scenario file that leaves it
  // out, or says `auto`, gets the rule: every robot in fleets of up to auto_broadcast_fleet robots, the
  // auto_offer_to best in larger ones (scenarios built in code keep 0 unless they set it).
  std::uint32_t offer_to = 0;
  static constexpr std::uint32_t auto_offer_to = 8;
  static constexpr std::size_t auto_broadcast_fleet = 16;
  int queue = 1;                          // missions a robot may hold (running, reserved, queued); 1: the thesis
  bool close_when_answered = false;       // a round closes once every robot called has answered
  // [s] a mission without a bid while no robot called is busy fails (unallocated) after this; 0: never
  double unallocated_wait = 600.0;
  // estimates: calibrated: robots estimate travel at their speed limit and energy from their battery's
  // drain (planning::calibrated_estimates), bid only for work that ends above the low threshold, and
  // charge between missions when they decline work for it; thesis (false): the model's figures.
  bool calibrated_estimates = false;
};

struct BatteryParams {
  double check_period = 5.0;              // [s] while OK
  double low_threshold = 30.0;            // [%]
  double charge_bid_window = 5.0;         // [s]
  double charge_award_window = 2.0;       // [s]
  double arrival_margin = 30.0;           // [s] a reserved spot waits this long past the robot's ETA
  double charge_tick = 1.0;               // [s] between charge deliveries
};

struct NoiseParams {
  double speed = 0.05;                    // execution speed factor uniform in [1 - speed, 1 + speed]
  double duration = 0.1;                  // timed tasks last duration * uniform[1 - d, 1 + d]
};

// Restart intensities of the supervision tree (actors/scenario_tree.hpp).
struct SupervisionParams {
  struct Intensity {
    int restarts = 5;
    double period = 60.0;                 // [s]
  };
  Intensity scenario{3, 60.0};
  Intensity services{5, 60.0};
  Intensity stations{5, 60.0};
  Intensity fleet{10, 60.0};
  Intensity owners{5, 60.0};
  double restart_delay = 1.0;             // [s]
};

// Where a fault of the schedule was declared, for errors.
struct FaultEntry {
  std::string entry;
  int line = 0;
};

struct Scenario {
  std::string name;
  std::string file;                       // the scenario file
  std::vector<Parameter> parameters;      // declared, with the values this scenario was read with
  std::uint64_t seed = 1;
  WorldSpec world;
  std::map<std::string, planning::Position> positions;  // declared in the scenario
  std::map<std::string, planning::RobotModel> models;   // by model name
  std::vector<RobotSpec> robots;
  std::vector<StationSpec> stations;
  std::vector<MissionSpec> missions;
  AuctionParams auction;
  BatteryParams battery;
  NoiseParams noise;
  SupervisionParams supervision;
  FaultSchedule faults;                   // injected during the run (and by the CLI's --fault)
  std::vector<FaultEntry> fault_entries;  // one per faults.faults entry declared in the file
  double status_period = 1.0;             // [s] robots report to the directory
  double control_rate = 20.0;             // [Hz] physics stepping
  double max_time = 36000.0;              // [s] simulated; the run stops there
  std::vector<ReferenceResult> references; // published results for some of its configurations
  // What was accepted but may not be what the file means (config/parameter_effects.hpp): a parameter
  // that nothing uses, an extending file's robots cut by its base's robot_count. `--strict` refuses them.
  std::vector<ConfigError> warnings;
  double memory_estimate = 0.0;           // [bytes] what a run will need (config/memory_estimate.hpp)
  std::string memory_detail;              // how the estimate is made up
};

} // namespace hemuro::config
