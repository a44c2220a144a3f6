// bench_web: what watching a run costs it. A 100-robot run of the empty world
// (300 inspectPlace missions on the hospital's named positions, offered at
// t = 0, robot samples traced), in virtual time as fast as the CPU allows,
// alone and then with the dashboard serving 20 server-sent-event clients that
// read every event (in this process, on loopback: on a 2-core machine they
// compete with the run for the CPU, a harder case than browsers elsewhere).
// Runs alternate; the medians of each are compared: wall time (what a user
// sees, with the CPU shared by the clients and whatever else runs), and the CPU
// time of the thread that drives the run (its own extra work: publishing).
//
// Usage: bench_web [--runs N]   (default 5 of each)

#include "config/scenario_file.hpp"
#include "runtime/prepared_run.hpp"
#include "runtime/run.hpp"
#include "web/dashboard.hpp"
#include "web/live_pump.hpp"

#include <httplib.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <ctime>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

using namespace hemuro;

namespace {

constexpr std::size_t robots = 100;
constexpr std::size_t clients = 20;

config::Scenario hundred_robots() {
  config::Scenario s = config::load_scenario(std::string{HEMURO_SOURCE_DIR} + "/scenarios/empty.yaml");
  s.name = "bench_web";
  const auto first = s.robots.front();
  s.robots.clear();
  std::vector<std::string> places;
  for (const auto& [name, p] : s.positions) places.push_back(name);
  for (std::size_t i = 0; i < robots; ++i) {
    auto r = first;
    r.name = "R" + std::to_string(i);
    r.start.value = {-10.0 + static_cast<double>(i % 10) * 2.0, 2.0 + static_cast<double>(i / 10) * 1.5, 0};
    s.robots.push_back(r);
  }
  const auto mission = s.missions.front();
  s.missions.clear();
  for (std::size_t i = 0; i < 3 * robots; ++i) {
    auto m = mission;
    m.id = "M" + std::to_string(i);
    m.task = "inspectPlace";
    m.goals = {m.goals.front()};
    m.goals.front().name = places[i % places.size()];
    m.goals.front().value = s.positions.at(places[i % places.size()]);
    m.deadline = 1000;
    s.missions.push_back(m);
  }
  return s;
}

// CPU time of the calling thread, the one that drives a virtual-time run [s].
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Watched {
  double wall_s = 0;
  double run_cpu_s = 0;                // of the driving thread
  std::uint64_t events = 0;            // in the run's history
  std::uint64_t delivered = 0;         // events handed to the clients, all together
  std::uint64_t client_bytes = 0;
  std::uint64_t dropped = 0;           // lost to the clients' bound
  std::uint64_t feed_dropped = 0;      // lost by the recorder's feed
  std::size_t connected = 0;
};

Watched run_once(const runtime::PreparedRun& prepared, bool watched) {
  runtime::RunOptions options;
  Watched w;
  if (!watched) {
    const double cpu = thread_cpu_s();
    const auto result = runtime::run_scenario(prepared, options);
    w.run_cpu_s = thread_cpu_s() - cpu;
    w.wall_s = result.summary.wall_s;
    w.events = result.history.size();
    return w;
  }
  auto feed = std::make_shared<history::LiveFeed>();
  auto log = std::make_shared<web::EventLog>();
  auto control = std::make_shared<runtime::RunControl>();
  options.live_feed = feed;
  options.control = control;
  web::DashboardOptions o;
  o.endpoint = {"127.0.0.1", 0};
  web::Dashboard dashboard(web::scene_of(prepared.scenario, *prepared.world), log, control, o);
  const int port = dashboard.start();
  std::atomic<std::uint64_t> bytes{0};
  std::atomic<std::size_t> connected{0};
  std::vector<std::thread> readers;
  for (std::size_t i = 0; i < clients; ++i)
    readers.emplace_back([&, port] {
      httplib::Client c("127.0.0.1", port);
      c.set_read_timeout(30);
      bool counted = false;
      c.Get("/api/events", [&](const char* data, std::size_t n) {
        if (!counted) connected += counted = true;
        bytes += n;
        return std::string_view(data, n).find("event: finished") == std::string_view::npos;
      });
    });
  while (dashboard.counters().streams_open < clients) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  {
    web::LivePump pump(feed, log);
    const double cpu = thread_cpu_s();
    const auto result = runtime::run_scenario(prepared, options);
    w.run_cpu_s = thread_cpu_s() - cpu;
    w.wall_s = result.summary.wall_s;
    w.events = result.history.size();
    w.feed_dropped = feed->counters().dropped;
  }
  for (auto& t : readers) t.join();
  w.delivered = log->counters().delivered;
  w.dropped = dashboard.counters().events_dropped;
  w.client_bytes = bytes;
  w.connected = connected;
  return w;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
  spdlog::set_level(spdlog::level::warn);
  int runs = 5;
  if (argc > 2 && std::strcmp(argv[1], "--runs") == 0) runs = std::max(1, std::atoi(argv[2]));
  const auto prepared = runtime::prepare_run(hundred_robots());
  run_once(prepared, false);  // warm up: caches, allocator
  std::vector<double> alone, watched, alone_cpu, watched_cpu;
  Watched last;
  for (int i = 0; i < runs; ++i) {
    const Watched solo = run_once(prepared, false);
    alone.push_back(solo.wall_s);
    alone_cpu.push_back(solo.run_cpu_s);
    last = run_once(prepared, true);
    watched.push_back(last.wall_s);
    watched_cpu.push_back(last.run_cpu_s);
  }
  const double a = median(alone), b = median(watched);
  const double ac = median(alone_cpu), bc = median(watched_cpu);
  std::printf("web_robots %zu robots\n", robots);
  std::printf("web_sse_clients %zu clients\n", last.connected);
  std::printf("web_history_events %llu events\n", static_cast<unsigned long long>(last.events));
  std::printf("web_run_alone_wall %.3f s\n", a);
  std::printf("web_run_watched_wall %.3f s\n", b);
  std::printf("web_slowdown %.1f %%\n", 100.0 * (b - a) / a);
  std::printf("web_run_thread_cpu_alone %.3f s\n", ac);
  std::printf("web_run_thread_cpu_watched %.3f s\n", bc);
  std::printf("web_run_thread_cpu_slowdown %.1f %%\n", 100.0 * (bc - ac) / ac);
  std::printf("web_events_delivered_per_client %.0f events\n",
              static_cast<double>(last.delivered) / static_cast<double>(clients));
  std::printf("web_client_bytes_per_client %.0f bytes\n", static_cast<double>(last.client_bytes) / clients);
  std::printf("web_events_dropped %llu events\n", static_cast<unsigned long long>(last.dropped + last.feed_dropped));
  return 0;
}
