#pragma once
// The limits of scenario and model files, on top of those of every YAML file (input/limits.hpp:
// size, nesting, nodes, each bounded by the memory this process may use). A fleet's size is bounded
// by what a run of it would use: its memory, estimated from its counts (config/memory_estimate.hpp),
// and the timer events it fires per simulated second (config/workload.hpp). Stated in
// docs/scenario-format.md, "Limits".

#include <cstddef>

namespace hemuro::config::limits {

// -- structure --
inline constexpr int max_extends_depth = 8;            // scenario files extending each other
inline constexpr std::size_t max_model_files = 64;
inline constexpr std::size_t max_spots = 100;          // per station
inline constexpr long long max_mission_rounds = 1'000'000'000;  // the missions they make: within memory
inline constexpr long long max_repeat = 1000;          // a model file's `repeat`
inline constexpr std::size_t max_steps = 10'000;       // of one task, after its repeats
inline constexpr std::size_t max_footprint_corners = 64; // of a model file's motion.footprint

// -- names: robots, stations, spots, models, missions (printable UTF-8) and the scenario (a folder name) --
inline constexpr std::size_t max_name_bytes = 64;

// -- numbers --
inline constexpr double min_duration = 0.001;          // [s] every duration: deadlines, windows, periods, ticks
inline constexpr double max_seconds = 1e6;             // [s] every time and duration (11.6 days; timers count
                                                       //     nanoseconds in 64 bits and overflow near 9.2e9 s)
inline constexpr double max_coordinate = 1e6;          // [m] every coordinate of a position

// -- work --
// Timer events per simulated second: world steps, status reports, battery checks, charge ticks and
// re-offers of missions, counted as if each ran all the time (config/workload.hpp). 10,000 robots at
// the default periods fire about 32,000.
inline constexpr double max_event_rate = 1e6;

} // namespace hemuro::config::limits
