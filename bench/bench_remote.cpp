// bench_remote: mission allocation across processes against raw CAF remote round trips, measured in
// the same run (issue 10).
//
// Raw round trips (bench/remote_round_trips.hpp): a trivial actor in a child process on 127.0.0.1,
// asked sequentially (one request in flight) by an actor of this process over CAF's BASP on TCP
// loopback, both systems configured as hemuro's nodes are. Measured for a few seconds before and after
// the allocation run; `raw_remote_round_trips_per_second` is the mean of the two (both are printed).
//
// Allocations: `hemuro run SCENARIO --nodes 2 --realtime=F` (the real binary: a world node and a
// robots node, two processes besides this one, on loopback), on a generated scenario
// (bench/remote_scenario.hpp): every robot on the robots node, the owner on the world node, so every
// call for proposals, proposal, award, confirmation and start crosses the link (the robots price their
// bids from their own route oracle: no path query crosses it on the empty world). Waves of missions,
// one per robot, are offered at once while the robots are idle; the first wave is a warm-up. A mission
// is allocated when its owner books it started: the robot confirmed the award (history
// `mission_started`). A wave's allocation phase runs from its offer time (the owner's timer, before the
// directory's lookup) to the last start of its missions; `remote_allocations_per_second` is the
// missions allocated over the sum of the timed waves' phases, in wall seconds (simulated time is wall
// time since the run's origin times F on every node, so a simulated span over F is its wall span).
// Missions run between the waves and are not timed.
//
// Why this set-up: bid windows, award windows and re-offer intervals are simulated seconds, and a
// distributed run is in scaled real time, so the protocol's timers would bound the rate, not the link.
// The auction runs at the responsive pace (a round closes once every robot called has answered; re-offers
// after 1 s) and F is the largest the CLI allows for the world's 20 Hz steps (100: a re-offer is 10 ms,
// a bid's seeded latency of at most 0.05 s is 0.5 ms). Each call goes to the `offer_to` nearest idle
// robots (the directory's index); the joint allocator gives each robot at most one mission of a round,
// and a mission whose callees all won others waits for a later round.
//
// The outputs, the owners' journals among them, go to /dev/shm (memory) unless --on-disk: the owner
// syncs its journal before every start (fdatasync), one start after another, and on this machine's disk
// that alone bounds one owner to about 300 starts a second; in memory the figure is the link's and the
// protocol's.
//
// Fairness: the raw figure is one sequential round trip at a time (1 / latency); a wave's auctions run
// concurrently (each needs at least two round trips in sequence: the call and the proposal, the award
// and the confirmation), so
// `ratio` compares the protocol's throughput with the link's latency, as issue 10 asks. The latency of
// one allocation is printed beside it (`allocation_latency_ms`, and in round trips), and where it goes
// (`first_round_close_ms`: the bids of the whole wave; `award_to_start_ms`; the missions left to later
// rounds). Both figures come from the same machine within seconds; on a shared machine either may be
// slowed by others' work.
//
// Messages per allocated mission: the run's counted messages (summary.json: every node's actors; not
// timers or traces) over the missions allocated, the warm-up's included: the auction and everything the
// run does besides (missions executed, status reports, the world's motion updates);
// `owner_messages_per_allocated_mission` is the owner's share (proposals, refusals, confirmations, outcomes).
//
// Usage: bench_remote [--robots N] [--waves W] [--offer-to K] [--allocator NAME] [--realtime F]
//                     [--status-period S] [--round-trip-s S] [--keep DIR] [--on-disk]

#include "bench/remote_round_trips.hpp"
#include "bench/remote_scenario.hpp"
#include "history/jsonl.hpp"
#include "test/cli/cli_process.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace hemuro;

namespace {

struct Options {
  bench::RemoteSetup setup;
  double realtime = 100.0;
  double round_trip_s = 3.0;
  fs::path keep;
  bool on_disk = false;
};

nlohmann::json read_json(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + " is missing");
  return nlohmann::json::parse(in);
}

struct Allocation {
  std::size_t allocated = 0;       // missions started on a robot of another process
  std::size_t elsewhere = 0;       // started on a robot of the world node (none expected)
  std::size_t first_auction = 0;   // of those allocated, in their wave's first round
  std::size_t warmup = 0;          // allocated in the warm-up wave (not timed)
  double phase_wall_s = 0.0;       // the waves' allocation phases, summed
  double first_round_wall_s = 0.0; // the same up to the last start of each wave's first round
  double latency_s = 0.0;          // median, wall: from the wave's offer time to the mission's start
  double bids_s = 0.0;             // median, wall: from the wave's offer time to its first round's close
  double award_s = 0.0;            // median, wall: from the award to the start (the winner's confirmation)
  double offers_per_mission = 0.0;
};

// Wave 0 is not timed: its auctions meet the first proxies, connections and directory entries.
constexpr std::size_t warmup_waves = 1;

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

Allocation allocation(const fs::path& out, const Options& o, const std::set<std::string>& remote) {
  struct Track {
    const history::Event* start = nullptr;  // the first
    double awarded = -1.0, first_close = -1.0;
    std::size_t offers = 0;
  };
  const auto events = history::read_jsonl(out / "history.jsonl");
  std::map<std::string, Track> missions;
  for (const auto& e : events) {
    if (e.mission.empty()) continue;
    Track& t = missions[e.mission];
    if (t.start) continue;
    if (e.kind == history::Kind::mission_offered) ++t.offers;
    if (e.kind == history::Kind::mission_awarded) t.awarded = e.time;
    if (e.kind == history::Kind::step_closed && e.auction == 1 && e.reason == "closed") t.first_close = e.time;
    if (e.kind == history::Kind::mission_started) t.start = &e;
  }
  Allocation a;
  std::vector<double> last(o.setup.waves, -1.0), last_first(o.setup.waves, -1.0), latencies, bids, awards;
  std::size_t offers = 0;
  for (const auto& [mission, t] : missions) {
    if (!t.start) continue;
    if (!remote.count(t.start->robot)) {
      ++a.elsewhere;
      continue;
    }
    const std::size_t w = bench::wave_of(mission);
    if (w < warmup_waves) {
      ++a.warmup;
      continue;
    }
    const double due = o.setup.wave_at(w), at = t.start->time;
    ++a.allocated;
    a.first_auction += t.start->auction == 1;
    offers += t.offers;
    last[w] = std::max(last[w], at);
    if (t.start->auction == 1) last_first[w] = std::max(last_first[w], at);
    latencies.push_back((at - due) / o.realtime);
    if (t.first_close >= 0) bids.push_back((t.first_close - due) / o.realtime);
    if (t.awarded >= 0) awards.push_back((at - t.awarded) / o.realtime);
  }
  for (std::size_t w = 0; w < last.size(); ++w) {
    if (last[w] >= 0) a.phase_wall_s += (last[w] - o.setup.wave_at(w)) / o.realtime;
    if (last_first[w] >= 0) a.first_round_wall_s += (last_first[w] - o.setup.wave_at(w)) / o.realtime;
  }
  a.latency_s = median(latencies);
  a.bids_s = median(bids);
  a.award_s = median(awards);
  if (a.allocated) a.offers_per_mission = static_cast<double>(offers) / static_cast<double>(a.allocated);
  return a;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    auto number = [&] { return std::strtod(argv[++i], nullptr); };
    if (a == "--robots" && more) o.setup.robots = static_cast<std::size_t>(number());
    else if (a == "--waves" && more) o.setup.waves = static_cast<std::size_t>(number());
    else if (a == "--offer-to" && more) o.setup.offer_to = static_cast<std::uint32_t>(number());
    else if (a == "--allocator" && more) o.setup.allocator = argv[++i];
    else if (a == "--status-period" && more) o.setup.status_period = number();
    else if (a == "--realtime" && more) o.realtime = number();
    else if (a == "--round-trip-s" && more) o.round_trip_s = number();
    else if (a == "--keep" && more) o.keep = argv[++i];
    else if (a == "--on-disk") o.on_disk = true;
    else {
      std::fprintf(stderr, "usage: bench_remote [--robots N] [--waves W] [--offer-to K] [--allocator NAME] "
                           "[--realtime F] [--status-period S] [--round-trip-s S] [--keep DIR] [--on-disk]\n");
      std::exit(1);
    }
  }
  if (o.setup.robots == 0 || o.setup.waves <= warmup_waves || !(o.realtime > 0)) {
    std::fprintf(stderr, "bench_remote: --robots must be at least 1, --waves at least 2, --realtime above 0\n");
    std::exit(1);
  }
  return o;
}

// The scratch folder: the scenario and the run's outputs (its journals among them); removed at the end
// unless --keep names one. In memory (/dev/shm) unless --on-disk: see the header.
fs::path scratch_root(bool on_disk) {
  std::error_code ec;
  if (!on_disk && fs::is_directory("/dev/shm", ec)) return "/dev/shm";
  return fs::temp_directory_path();
}

struct Scratch {
  fs::path path;
  bool keep;
  Scratch(const fs::path& keep_dir, bool on_disk)
    : path(keep_dir.empty() ? scratch_root(on_disk) / ("hemuro_bench_remote_" + std::to_string(getpid())) : keep_dir),
      keep(!keep_dir.empty()) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Scratch() {
    if (!keep) fs::remove_all(path);
  }
};

int run(const Options& o, const std::string& self) {
  const auto began = std::chrono::steady_clock::now();
  Scratch scratch(o.keep, o.on_disk);
  const auto before = bench::measure_round_trips(self, o.round_trip_s);

  const fs::path scenario = bench::write_remote_scenario(scratch.path, fs::path(HEMURO_SOURCE_DIR) / "models", o.setup);
  const fs::path out = scratch.path / "out";
  char factor[32];
  std::snprintf(factor, sizeof factor, "--realtime=%g", o.realtime);
  test::CliOptions cli;
  cli.address_space_mb = 0;
  cli.deadline_s = 50;
  const auto nodes = test::run_hemuro(
    {"run", scenario.string(), "--nodes", "2", factor, "--quiet", "--log-level", "off", "--out", out.string()}, cli);
  if (nodes.exit_code != 0) {  // no figure of a run that did not allocate everything (a lost node, a timeout)
    std::fprintf(stderr, "bench_remote: hemuro run --nodes 2 ended with exit %d%s\n%s%s\n", nodes.exit_code,
                 nodes.timed_out ? " (past its deadline: killed)" : "", nodes.out.c_str(), nodes.err.c_str());
    return 1;
  }

  const auto after = bench::measure_round_trips(self, o.round_trip_s);

  std::set<std::string> remote;
  for (const auto& n : read_json(out / "nodes.json"))
    for (const auto& r : n["robots"]) remote.insert(r.get<std::string>());
  const auto summary = read_json(out / "summary.json");
  const Allocation a = allocation(out, o, remote);

  const double raw = 0.5 * (before.per_second() + after.per_second());
  const double raw_us = 0.5 * (before.median_us + after.median_us);
  const double rate = a.phase_wall_s > 0 ? static_cast<double>(a.allocated) / a.phase_wall_s : 0.0;
  const auto messages = summary.value("messages", std::uint64_t{0});
  const auto by = summary.value("messages_by_receiver", nlohmann::json::object());
  const std::size_t all_allocated = a.allocated + a.warmup;
  const double per = all_allocated ? 1.0 / static_cast<double>(all_allocated) : 0.0;

  std::printf("robots_remote %zu robots\n", remote.size());
  std::printf("missions_declared %zu missions (%zu waves of %zu, the first a warm-up)\n", o.setup.missions(), o.setup.waves,
              o.setup.robots);
  std::printf("missions_timed %zu missions\n", o.setup.robots * (o.setup.waves - warmup_waves));
  std::printf("missions_allocated %zu missions (timed waves; %zu in the warm-up)\n", a.allocated, a.warmup);
  std::printf("missions_allocated_on_world_node %zu missions\n", a.elsewhere);
  std::printf("missions_completed %zu missions\n", summary.value("missions_completed", std::size_t{0}));
  std::printf("realtime_factor %g\n", o.realtime);
  std::printf("journals_on %s\n", !o.keep.empty() ? "the --keep folder" : scratch.path.parent_path() == "/dev/shm" ? "memory" : "disk");
  std::printf("offer_to %u robots\n", o.setup.offer_to);
  std::printf("allocation_phase_s %.4f s\n", a.phase_wall_s);
  std::printf("allocation_latency_ms %.2f ms (median, offer time to start)\n", 1e3 * a.latency_s);
  std::printf("first_round_close_ms %.2f ms (median, offer time to the close of the wave's first round)\n", 1e3 * a.bids_s);
  std::printf("award_to_start_ms %.2f ms (median)\n", 1e3 * a.award_s);
  std::printf("allocated_in_first_round %zu missions\n", a.first_auction);
  if (a.first_round_wall_s > 0)
    std::printf("first_round_allocations_per_second %.0f (the missions of first rounds over their phases)\n",
                static_cast<double>(a.first_auction) / a.first_round_wall_s);
  std::printf("offers_per_allocated_mission %.2f offers\n", a.offers_per_mission);
  std::printf("raw_round_trips_before_per_second %.0f\n", before.per_second());
  std::printf("raw_round_trips_after_per_second %.0f\n", after.per_second());
  std::printf("round_trip_us %.1f us (median)\n", raw_us);
  if (raw_us > 0) std::printf("allocation_latency_round_trips %.1f round trips\n", 1e6 * a.latency_s / raw_us);
  std::printf("messages_per_allocated_mission %.1f messages\n", static_cast<double>(messages) * per);
  std::printf("owner_messages_per_allocated_mission %.1f messages\n", by.value("owner", 0.0) * per);
  std::printf("agent_messages_per_allocated_mission %.1f messages\n", by.value("agent", 0.0) * per);
  std::printf("run_wall_s %.2f s\n", nodes.wall_s);
  std::printf("remote_allocations_per_second %.0f\n", rate);
  std::printf("raw_remote_round_trips_per_second %.0f\n", raw);
  std::printf("ratio %.3f\n", raw > 0 ? rate / raw : 0.0);
  std::printf("bench_wall_s %.1f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count());
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string{argv[1]} == bench::pong_flag) return bench::serve_pong();
  spdlog::set_level(spdlog::level::warn);
  const Options o = parse(argc, argv);
  try {
    return run(o, fs::read_symlink("/proc/self/exe").string());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_remote: %s\n", e.what());
    return 1;
  }
}
