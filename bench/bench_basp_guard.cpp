// bench_basp_guard: what the BASP guard (cluster/basp_guard.hpp) costs a remote round trip. Two actor
// systems in this process, on loopback, configured as nodes are (cluster/middleman.hpp, every protocol
// announced): one publishes an echo actor; the other asks it, straight to the middleman's port and
// through a guard in front of it, in alternating rounds. Figures: the median and 99th percentile of a
// small message's round trip, and the mean of a 1 MiB string's.
//
// Usage: bench_basp_guard [--rounds N]   (default 4 rounds of 2,000 small and 50 large round trips each)

#include "cluster/basp_frame.hpp"
#include "cluster/basp_guard.hpp"
#include "cluster/middleman.hpp"
#include "protocols/registry.hpp"

#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/event_based_actor.hpp>
#include <caf/io/middleman.hpp>
#include <caf/scoped_actor.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

double micros(Clock::duration d) { return std::chrono::duration<double, std::micro>(d).count(); }

// Round trip times [µs] of `n` requests carrying `payload` to `echo`.
std::vector<double> round_trips(caf::actor_system& sys, const caf::actor& echo, const std::string& payload, int n) {
  caf::scoped_actor self{sys};
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    const auto start = Clock::now();
    self->request(echo, std::chrono::seconds(10), payload)
      .receive([&](const std::string&) { out.push_back(micros(Clock::now() - start)); },
               [&](const caf::error& e) { std::fprintf(stderr, "round trip failed: %s\n", sys.render(e).c_str()); });
  }
  return out;
}

double percentile(std::vector<double> xs, double p) {
  if (xs.empty()) return 0;
  std::sort(xs.begin(), xs.end());
  return xs[static_cast<std::size_t>(p * static_cast<double>(xs.size() - 1))];
}

double mean(const std::vector<double>& xs) {
  double sum = 0;
  for (double x : xs) sum += x;
  return xs.empty() ? 0 : sum / static_cast<double>(xs.size());
}

void node_config(caf::actor_system_config& cfg) {
  hemuro::proto::register_protocols(cfg);
  hemuro::cluster::configure_middleman(cfg);
}

} // namespace

int main(int argc, char** argv) {
  int rounds = 4;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--rounds") == 0) rounds = std::max(1, std::atoi(argv[i + 1]));
  caf::actor_system_config server_cfg, client_cfg;
  node_config(server_cfg);
  node_config(client_cfg);
  caf::actor_system server{server_cfg}, client{client_cfg};
  auto echo = server.spawn([]() -> caf::behavior { return {[](const std::string& s) { return s; }}; });
  auto inner = server.middleman().publish(echo, 0, "127.0.0.1", true);
  if (!inner) return std::fprintf(stderr, "cannot publish: %s\n", server.render(inner.error()).c_str()), 1;
  hemuro::cluster::BaspGuardOptions options;
  options.known_types = hemuro::cluster::known_type_names(server.config());
  hemuro::cluster::BaspGuard guard({"127.0.0.1", 0}, *inner, options);
  auto direct = client.middleman().remote_actor("127.0.0.1", *inner);
  auto guarded = client.middleman().remote_actor("127.0.0.1", guard.port());
  if (!direct || !guarded) return std::fprintf(stderr, "cannot reach the echo actor\n"), 1;
  const std::string small = "ping", large(1 << 20, 'x');
  std::vector<double> small_direct, small_guarded, large_direct, large_guarded;
  const auto add = [](std::vector<double>& to, const std::vector<double>& xs) { to.insert(to.end(), xs.begin(), xs.end()); };
  round_trips(client, *direct, small, 200);  // warm up both paths
  round_trips(client, *guarded, small, 200);
  for (int r = 0; r < rounds; ++r) {
    add(small_direct, round_trips(client, *direct, small, 2000));
    add(small_guarded, round_trips(client, *guarded, small, 2000));
    add(large_direct, round_trips(client, *direct, large, 50));
    add(large_guarded, round_trips(client, *guarded, large, 50));
  }
  std::printf("round_trip_median_direct %.1f us\n", percentile(small_direct, 0.5));
  std::printf("round_trip_median_guarded %.1f us\n", percentile(small_guarded, 0.5));
  std::printf("round_trip_p99_direct %.1f us\n", percentile(small_direct, 0.99));
  std::printf("round_trip_p99_guarded %.1f us\n", percentile(small_guarded, 0.99));
  std::printf("round_trip_1MiB_mean_direct %.1f us\n", mean(large_direct));
  std::printf("round_trip_1MiB_mean_guarded %.1f us\n", mean(large_guarded));
  caf::anon_send_exit(echo, caf::exit_reason::user_shutdown);
  return 0;
}
