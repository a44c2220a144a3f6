#include "bench/remote_round_trips.hpp"

#include "cluster/middleman.hpp"

#include <caf/actor_system.hpp>
#include <caf/actor_system_config.hpp>
#include <caf/event_based_actor.hpp>
#include <caf/io/middleman.hpp>

#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

namespace hemuro::bench {

namespace {

using steady = std::chrono::steady_clock;

void configure(caf::actor_system_config& cfg) {
  cfg.set("scheduler.max-threads", 2);
  cluster::configure_middleman(cfg);
}

// The pong child, known by its pid: told to end by closing its standard input, reaped within 3 s or killed.
struct PongChild {
  pid_t pid = -1;
  int to_child = -1, from_child = -1;

  explicit PongChild(const std::string& self) {
    int in[2], out[2];
    if (pipe(in) != 0 || pipe(out) != 0) throw std::runtime_error("pipe failed");
    pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGKILL);
      dup2(in[0], STDIN_FILENO);
      dup2(out[1], STDOUT_FILENO);
      close(in[0]), close(in[1]), close(out[0]), close(out[1]);
      execl(self.c_str(), self.c_str(), pong_flag, static_cast<char*>(nullptr));
      _exit(126);
    }
    close(in[0]), close(out[1]);
    to_child = in[1];
    from_child = out[0];
  }

  ~PongChild() {
    close(to_child);
    close(from_child);
    const auto deadline = steady::now() + std::chrono::seconds(3);
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
      if (steady::now() > deadline) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }

  // The port line it prints once it listens (at most 10 s).
  std::uint16_t port() const {
    std::string line;
    const auto deadline = steady::now() + std::chrono::seconds(10);
    while (line.find('\n') == std::string::npos) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - steady::now()).count();
      pollfd p{from_child, POLLIN, 0};
      if (left <= 0 || poll(&p, 1, static_cast<int>(left)) <= 0) throw std::runtime_error("the pong child did not listen within 10 s");
      char buffer[64];
      const ssize_t n = read(from_child, buffer, sizeof buffer);
      if (n <= 0) throw std::runtime_error("the pong child ended before it listened");
      line.append(buffer, static_cast<std::size_t>(n));
    }
    const long port = std::strtol(line.c_str(), nullptr, 10);
    if (port <= 0 || port > 65535) throw std::runtime_error("the pong child printed no port: " + line);
    return static_cast<std::uint16_t>(port);
  }
};

struct PingState {
  caf::actor pong;
  steady::time_point start;
  steady::duration measure{};
  std::int32_t warmup = 500;  // round trips before the clock starts: connection set-up, first allocations
  std::vector<double> samples_us;
  std::promise<RoundTrips> done;
};

void ping_next(caf::event_based_actor* self, std::shared_ptr<PingState> s) {
  const auto sent = steady::now();
  self->request(s->pong, caf::infinite, std::int32_t{7})
    .then(
      [self, s, sent](std::int32_t) {
        const auto now = steady::now();
        if (s->warmup > 0) {
          if (--s->warmup == 0) s->start = now;
        } else {
          s->samples_us.push_back(std::chrono::duration<double, std::micro>(now - sent).count());
          if (now - s->start >= s->measure) {
            RoundTrips r;
            r.count = s->samples_us.size();
            r.wall_s = std::chrono::duration<double>(now - s->start).count();
            std::nth_element(s->samples_us.begin(), s->samples_us.begin() + s->samples_us.size() / 2, s->samples_us.end());
            r.median_us = s->samples_us[s->samples_us.size() / 2];
            s->done.set_value(r);
            self->quit();
            return;
          }
        }
        ping_next(self, s);
      },
      [self, s](const caf::error& e) {
        s->done.set_exception(std::make_exception_ptr(std::runtime_error("round trip failed: " + to_string(e))));
        self->quit();
      });
}

} // namespace

RoundTrips measure_round_trips(const std::string& self, double seconds) {
  PongChild child(self);
  const std::uint16_t port = child.port();
  caf::actor_system_config cfg;
  configure(cfg);
  caf::actor_system sys{cfg};
  auto pong = sys.middleman().remote_actor("127.0.0.1", port);
  if (!pong) throw std::runtime_error("cannot reach the pong child at 127.0.0.1:" + std::to_string(port) + ": " + sys.render(pong.error()));
  auto state = std::make_shared<PingState>();
  state->pong = *pong;
  state->measure = std::chrono::duration_cast<steady::duration>(std::chrono::duration<double>(seconds));
  auto result = state->done.get_future();
  sys.spawn([state](caf::event_based_actor* self) { ping_next(self, state); });
  if (result.wait_for(std::chrono::duration<double>(seconds + 20.0)) != std::future_status::ready)
    throw std::runtime_error("the round trips did not end within " + std::to_string(seconds + 20.0) + " s");
  return result.get();
}

int serve_pong() {
  caf::actor_system_config cfg;
  configure(cfg);
  caf::actor_system sys{cfg};
  auto pong = sys.spawn([]() -> caf::behavior { return {[](std::int32_t x) { return x; }}; });
  auto port = sys.middleman().publish(pong, 0, "127.0.0.1", true);
  if (!port) {
    std::fprintf(stderr, "bench_remote: pong: cannot listen: %s\n", sys.render(port.error()).c_str());
    return 1;
  }
  std::printf("%u\n", static_cast<unsigned>(*port));
  std::fflush(stdout);
  char c;
  while (read(STDIN_FILENO, &c, 1) > 0) {
  }
  caf::anon_send_exit(pong, caf::exit_reason::user_shutdown);
  return 0;
}

} // namespace hemuro::bench
