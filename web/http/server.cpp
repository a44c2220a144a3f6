#include "web/http/server.hpp"

#include "web/http/listener.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>

namespace hemuro::web::http {

namespace {

constexpr std::size_t read_chunk = 16 * 1024;
constexpr auto linger_time = std::chrono::milliseconds(1000);  // draining a closed connection's input

enum class Phase : std::uint8_t { reading, working, writing, streaming, closing };

struct Connection {
  int fd = -1;
  std::uint64_t id = 0;
  std::string remote;
  RequestReader reader;
  Phase phase = Phase::reading;
  Clock::time_point since;        // reading: idle since, or the request's first byte; writing: last progress
  bool request_started = false;
  std::string out;
  std::size_t out_at = 0;
  bool close_after = false;
  std::shared_ptr<EventStream> stream;
};

std::string address_of(const sockaddr_storage& a) {
  char text[INET6_ADDRSTRLEN] = {};
  if (a.ss_family == AF_INET) inet_ntop(AF_INET, &reinterpret_cast<const sockaddr_in&>(a).sin_addr, text, sizeof text);
  else if (a.ss_family == AF_INET6) inet_ntop(AF_INET6, &reinterpret_cast<const sockaddr_in6&>(a).sin6_addr, text, sizeof text);
  std::string s = text;
  if (s.rfind("::ffff:", 0) == 0 && s.find('.') != std::string::npos) s = s.substr(7);  // an IPv4 client of a dual-stack socket
  return s;
}

} // namespace

struct Server::Loop {
  std::vector<Route> routes;
  std::function<std::optional<Response>(const Request&)> before;
  ServerLimits limits;

  int listen_fd = -1;
  int wake_fd = -1;
  std::thread thread;
  std::vector<std::thread> workers;
  std::atomic<bool> stopping{false};

  // The loop's own: only its thread touches them.
  std::map<std::uint64_t, Connection> connections;  // by id: the oldest first
  std::map<std::string, std::size_t> per_address;
  std::uint64_t next_id = 1;
  std::size_t streams = 0;
  Clock::time_point accept_paused_until{};

  // Between the loop and the workers.
  struct Job {
    std::uint64_t connection;
    Request request;
    const Handler* handler;
  };
  struct Done {
    std::uint64_t connection;
    Response response;
    bool keep_alive;
  };
  std::mutex mutex;
  std::condition_variable job_ready;
  std::deque<Job> jobs;
  std::deque<Done> done;
  std::size_t jobs_in_hand = 0;  // queued or running

  mutable std::mutex counters_mutex;
  ServerCounters counters;

  template <class F>
  void count(F&& f) {
    std::lock_guard lock(counters_mutex);
    f(counters);
  }

  void wake() const {
    const std::uint64_t one = 1;
    [[maybe_unused]] const auto n = write(wake_fd, &one, sizeof one);
  }

  // -- connections --

  void close_connection(std::map<std::uint64_t, Connection>::iterator it) {
    Connection& c = it->second;
    if (c.stream) {
      --streams;
      count([](ServerCounters& k) { --k.streams_open; });
    }
    close(c.fd);
    if (auto a = per_address.find(c.remote); a != per_address.end() && --a->second == 0) per_address.erase(a);
    connections.erase(it);
    count([](ServerCounters& k) { --k.connections_open; });
  }

  // The oldest connection still reading a request (from `remote`, or from anyone when empty).
  std::map<std::uint64_t, Connection>::iterator oldest_reading(const std::string& remote) {
    auto best = connections.end();
    for (auto it = connections.begin(); it != connections.end(); ++it) {
      const Connection& c = it->second;
      if (c.phase != Phase::reading || (!remote.empty() && c.remote != remote)) continue;
      if (best == connections.end() || c.since < best->second.since) best = it;
    }
    return best;
  }

  // Makes room for one more connection from `remote`; false when every candidate is busy.
  bool make_room(const std::string& remote) {
    for (const bool per_client : {true, false}) {
      const auto from = per_address.find(remote);
      const bool over = per_client ? from != per_address.end() && from->second >= limits.max_per_address
                                   : connections.size() >= limits.max_connections;
      if (!over) continue;
      const auto victim = oldest_reading(per_client ? remote : std::string{});
      if (victim == connections.end()) return false;
      close_connection(victim);
      count([](ServerCounters& k) { ++k.connections_evicted; });
    }
    return true;
  }

  void accept_all(Clock::time_point now) {
    for (;;) {
      sockaddr_storage from{};
      socklen_t length = sizeof from;
      const int fd = accept4(listen_fd, reinterpret_cast<sockaddr*>(&from), &length, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) {
        if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM) {
          spdlog::warn("dashboard: cannot accept a connection: {}", std::strerror(errno));
          accept_paused_until = now + std::chrono::milliseconds(100);
        }
        return;
      }
      const std::string remote = address_of(from);
      count([](ServerCounters& k) { ++k.connections_accepted; });
      if (!make_room(remote)) {
        const std::string busy = serialize(Response::error(503, "too many connections from " + remote +
                                                                     " are busy: close some (a page needs two)"), false);
        [[maybe_unused]] const auto n = send(fd, busy.data(), busy.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
        close(fd);
        count([](ServerCounters& k) { ++k.connections_refused; });
        continue;
      }
      Connection c;
      c.fd = fd;
      c.id = next_id++;
      c.remote = remote;
      c.reader = RequestReader(limits.request);
      c.since = now;
      ++per_address[remote];
      connections.emplace(c.id, std::move(c));
      count([](ServerCounters& k) { ++k.connections_open; });
    }
  }

  // -- answering --

  void answer(Connection& c, Response response, bool keep_alive, Clock::time_point now) {
    if (response.stream && streams >= limits.max_streams) {
      count([](ServerCounters& k) { ++k.streams_refused; });
      response = Response::error(503, "this dashboard serves at most " + std::to_string(limits.max_streams) +
                                        " event streams at once: close another page and reload");
    }
    if (stopping) keep_alive = false;
    c.out = serialize(response, keep_alive);
    c.out_at = 0;
    c.since = now;
    if (response.stream) {
      c.stream = std::move(response.stream);
      c.phase = Phase::streaming;
      ++streams;
      count([](ServerCounters& k) { ++k.streams_open; });
      return;
    }
    c.phase = Phase::writing;
    c.close_after = !keep_alive;
  }

  void fail(Connection& c, int status, const std::string& message, Clock::time_point now) {
    count([](ServerCounters& k) { ++k.malformed; });
    answer(c, Response::error(status, message), false, now);
  }

  const Route* route_of(const Request& r, bool& path_known) const {
    path_known = false;
    for (const auto& route : routes) {
      if (route.path != r.path) continue;
      path_known = true;
      if (route.method == r.method) return &route;
    }
    return nullptr;
  }

  void dispatch(Connection& c, Clock::time_point now) {
    Request request = c.reader.take();
    request.remote = c.remote;
    c.request_started = false;
    count([](ServerCounters& k) { ++k.requests; });
    const bool keep_alive = request.keep_alive;
    if (before) {
      if (auto early = before(request)) return answer(c, std::move(*early), keep_alive, now);
    }
    bool path_known = false;
    const Route* route = route_of(request, path_known);
    if (!route)
      return answer(c, path_known ? Response::error(405, request.method + " is not served on " + request.path)
                                  : Response::error(404, "nothing is served on " + request.path),
                    keep_alive, now);
    if (route->dispatch == Dispatch::now) return answer(c, call(route->handler, request), keep_alive, now);
    {
      std::lock_guard lock(mutex);
      if (jobs_in_hand >= limits.max_queued) {
        count([](ServerCounters& k) { ++k.queue_refused; });
        return answer(c, Response::error(503, "the dashboard is busy: try again in a moment"), false, now);
      }
      ++jobs_in_hand;
      jobs.push_back({c.id, std::move(request), &route->handler});
    }
    job_ready.notify_one();
    c.phase = Phase::working;
  }

  static Response call(const Handler& handler, const Request& request) {
    try {
      return handler(request);
    } catch (const std::exception& e) {
      spdlog::warn("dashboard: a request failed: {}", e.what());
      return Response::error(500, std::string("the request failed: ") + e.what());
    } catch (...) {
      return Response::error(500, "the request failed");
    }
  }

  void work() {
    for (;;) {
      Job job;
      {
        std::unique_lock lock(mutex);
        job_ready.wait(lock, [this] { return stopping || !jobs.empty(); });
        if (jobs.empty()) return;
        job = std::move(jobs.front());
        jobs.pop_front();
      }
      Response response = call(*job.handler, job.request);
      {
        std::lock_guard lock(mutex);
        done.push_back({job.connection, std::move(response), job.request.keep_alive});
        --jobs_in_hand;
      }
      wake();
    }
  }

  void take_answers(Clock::time_point now) {
    std::deque<Done> ready;
    {
      std::lock_guard lock(mutex);
      ready.swap(done);
    }
    for (auto& d : ready) {
      auto it = connections.find(d.connection);
      if (it == connections.end()) continue;  // gone meanwhile
      answer(it->second, std::move(d.response), d.keep_alive, now);
      if (!advance(it->second, now)) close_connection(it);
    }
  }

  // -- input and output --

  // Whether the loop reads from the connection: a request's bytes while the reader wants them; from a
  // stream's client or a closing connection, whatever comes (dropped: only its end matters).
  static bool wants_input(const Connection& c) {
    switch (c.phase) {
      case Phase::reading:
      case Phase::writing: return c.reader.state() == RequestReader::State::need_more;
      case Phase::working: return false;
      case Phase::streaming:
      case Phase::closing: return true;
    }
    return false;
  }

  // Reads what is there; false when the connection is to be closed now.
  bool read_from(Connection& c, Clock::time_point now) {
    char buffer[read_chunk];
    while (wants_input(c)) {
      const ssize_t n = recv(c.fd, buffer, sizeof buffer, MSG_DONTWAIT);
      if (n == 0) return false;  // the client closed
      if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
      if (c.phase == Phase::streaming || c.phase == Phase::closing) continue;
      if (c.phase == Phase::reading && !c.request_started) {
        c.request_started = true;
        c.since = now;
      }
      c.reader.feed(std::string_view(buffer, static_cast<std::size_t>(n)));
    }
    return true;
  }

  // Writes what is pending; false when the connection is to be closed now.
  bool write_to(Connection& c, Clock::time_point now) {
    while (c.out_at < c.out.size()) {
      const ssize_t n = send(c.fd, c.out.data() + c.out_at, c.out.size() - c.out_at, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
      c.out_at += static_cast<std::size_t>(n);
      c.since = now;
    }
    c.out.clear();
    c.out_at = 0;
    return true;
  }

  // After reading or writing: the next phase. False when the connection is to be closed now.
  bool advance(Connection& c, Clock::time_point now) {
    for (;;) {
      switch (c.phase) {
        case Phase::reading:
          if (c.reader.state() == RequestReader::State::failed) {
            fail(c, c.reader.failure().status, c.reader.failure().message, now);
            continue;
          }
          if (c.reader.state() == RequestReader::State::complete) {
            dispatch(c, now);
            continue;
          }
          return true;
        case Phase::working:
          return true;
        case Phase::writing:
          if (!write_to(c, now)) return false;
          if (!c.out.empty()) return true;
          if (c.close_after) {
            shutdown(c.fd, SHUT_WR);
            c.phase = Phase::closing;
            c.since = now;
            return true;
          }
          c.phase = Phase::reading;
          c.since = now;
          c.request_started = c.reader.started();
          continue;
        case Phase::streaming:
          if (!write_to(c, now)) return false;
          if (!c.out.empty()) return true;
          if (c.stream->done()) return false;
          return true;
        case Phase::closing:
          return true;
      }
    }
  }

  // Asks every stream whose client keeps up for its next bytes.
  void feed_streams(Clock::time_point now) {
    for (auto it = connections.begin(); it != connections.end();) {
      Connection& c = it->second;
      if (c.phase == Phase::streaming && c.out.empty()) {
        c.out = c.stream->next(now);
        c.since = now;
        if (!advance(c, now)) {
          close_connection(it++);
          continue;
        }
      }
      ++it;
    }
  }

  std::optional<Clock::time_point> deadline_of(const Connection& c) const {
    switch (c.phase) {
      case Phase::reading: return c.since + (c.request_started ? limits.request_timeout : limits.idle_timeout);
      case Phase::working: return std::nullopt;
      case Phase::writing: return c.since + limits.write_timeout;
      case Phase::streaming:
        if (c.out.empty()) return std::nullopt;
        return c.since + limits.write_timeout;
      case Phase::closing: return c.since + linger_time;
    }
    return std::nullopt;
  }

  void expire(Clock::time_point now) {
    for (auto it = connections.begin(); it != connections.end();) {
      Connection& c = it->second;
      const auto deadline = deadline_of(c);
      if (!deadline || now < *deadline) {
        ++it;
        continue;
      }
      if (c.phase == Phase::reading && c.request_started) {
        // A slow request: told why, then closed.
        count([](ServerCounters& k) { ++k.connections_timed_out; });
        fail(c, 408, "the request did not arrive in " + std::to_string(limits.request_timeout.count()) + " ms", now);
        if (advance(c, now)) {
          ++it;
          continue;
        }
      } else if (c.phase != Phase::closing) {
        count([](ServerCounters& k) { ++k.connections_timed_out; });
      }
      close_connection(it++);
    }
  }

  void run() {
    std::vector<pollfd> fds;
    std::vector<std::uint64_t> ids;
    while (!stopping) {
      auto now = Clock::now();
      fds.clear();
      ids.clear();
      fds.push_back({wake_fd, POLLIN, 0});
      const bool accepting = now >= accept_paused_until;
      fds.push_back({accepting ? listen_fd : -1, POLLIN, 0});
      auto next = now + std::chrono::seconds(1);
      for (const auto& [id, c] : connections) {
        short events = 0;
        if (wants_input(c)) events |= POLLIN;
        if (!c.out.empty()) events |= POLLOUT;
        fds.push_back({c.fd, events, 0});
        ids.push_back(id);
        if (const auto d = deadline_of(c)) next = std::min(next, *d);
      }
      if (streams > 0) next = std::min(next, now + limits.tick);
      if (!accepting) next = std::min(next, accept_paused_until);
      const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(next - now).count();
      const int ready = poll(fds.data(), fds.size(), static_cast<int>(std::max<long long>(0, wait) + 1));
      if (ready < 0 && errno != EINTR) {
        spdlog::error("dashboard: poll failed: {}", std::strerror(errno));
        break;
      }
      now = Clock::now();
      if (fds[0].revents & POLLIN) {
        std::uint64_t n = 0;
        [[maybe_unused]] const auto r = read(wake_fd, &n, sizeof n);
      }
      take_answers(now);
      for (std::size_t i = 0; i < ids.size(); ++i) {
        const short revents = fds[i + 2].revents;
        auto it = connections.find(ids[i]);
        if (it == connections.end() || revents == 0) continue;
        Connection& c = it->second;
        bool keep = !(revents & (POLLERR | POLLNVAL));
        if (keep && (revents & (POLLIN | POLLHUP)) && wants_input(c)) keep = read_from(c, now);
        if (keep && (revents & POLLHUP) && !wants_input(c)) keep = false;  // gone: nothing to answer to
        if (keep) keep = advance(c, now);
        if (!keep) close_connection(it);
      }
      feed_streams(now);
      expire(now);
      if (fds[1].revents & POLLIN) accept_all(now);
    }
  }

  void shut() {
    stopping = true;
    if (wake_fd >= 0) wake();
    job_ready.notify_all();
    if (thread.joinable()) thread.join();
    for (auto& w : workers)
      if (w.joinable()) w.join();
    workers.clear();
    while (!connections.empty()) close_connection(connections.begin());
    if (listen_fd >= 0) close(listen_fd);
    if (wake_fd >= 0) close(wake_fd);
    listen_fd = wake_fd = -1;
  }
};

Server::Server(std::vector<Route> routes, std::function<std::optional<Response>(const Request&)> before,
               ServerLimits limits)
  : loop_(std::make_unique<Loop>()) {
  loop_->routes = std::move(routes);
  loop_->before = std::move(before);
  loop_->limits = limits;
}

Server::~Server() { stop(); }

int Server::start(const std::string& host, int port) {
  Loop& l = *loop_;
  const Listener listener = listen_exclusive(host, port);
  l.listen_fd = listener.fd;
  l.wake_fd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (l.wake_fd < 0) {
    close(l.listen_fd);
    l.listen_fd = -1;
    throw std::runtime_error(std::string("the dashboard cannot make its wake-up descriptor: ") + std::strerror(errno));
  }
  for (std::size_t i = 0; i < std::max<std::size_t>(1, l.limits.workers); ++i) l.workers.emplace_back([&l] { l.work(); });
  l.thread = std::thread([&l] { l.run(); });
  return listener.port;
}

void Server::stop() {
  if (loop_) loop_->shut();
}

ServerCounters Server::counters() const {
  std::lock_guard lock(loop_->counters_mutex);
  return loop_->counters;
}

} // namespace hemuro::web::http
