#pragma once
// Raw CAF remote round trips, the yardstick of bench_remote: a trivial actor (it answers each integer
// with the same integer) in a child process, published on 127.0.0.1 by CAF's middleman (BASP over TCP),
// and an event-based actor in this process that asks it sequentially, one request in flight, for a
// while. Both systems are configured as hemuro's nodes are (cluster/middleman.hpp: heartbeats and the
// connection timeout; the threaded scheduler with 2 threads).
//
// The child is this program run again with `pong_flag` (serve_pong), so that it starts from a fresh
// process, not from a fork of one with CAF's threads; it dies with this process (PR_SET_PDEATHSIG), ends
// when its standard input closes, and is reaped by its pid with a bounded wait (SIGKILL after 3 s).

#include <cstddef>
#include <string>

namespace hemuro::bench {

inline constexpr const char* pong_flag = "--serve-pong";

struct RoundTrips {
  std::size_t count = 0;
  double wall_s = 0.0;
  double median_us = 0.0;
  double per_second() const { return wall_s > 0 ? static_cast<double>(count) / wall_s : 0.0; }
};

// Runs a pong child from `self` (this program's path), measures for about `seconds` after a warm-up.
// Throws std::runtime_error when the child does not start or the link fails.
RoundTrips measure_round_trips(const std::string& self, double seconds);

// The child's side: publishes the pong actor, prints its port on standard output, serves until its
// standard input closes. Returns the process's exit code.
int serve_pong();

} // namespace hemuro::bench
