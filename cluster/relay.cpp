#include "cluster/relay.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <list>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace hemuro::cluster {

namespace {

constexpr std::size_t buffer_size = 64 * 1024;

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

void no_delay(int fd) {
  const int one = 1;
  setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

int listen_on_loopback(std::uint16_t& port) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0) throw std::runtime_error("the relay cannot make a socket");
  auto a = loopback(0);
  socklen_t len = sizeof a;
  if (bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || listen(fd, 16) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    close(fd);
    throw std::runtime_error("the relay cannot listen on 127.0.0.1");
  }
  port = ntohs(a.sin_port);
  return fd;
}

// -1 when the target does not answer.
int connect_to(std::uint16_t port) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  const auto a = loopback(port);
  if (connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    close(fd);
    return -1;
  }
  fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) | O_NONBLOCK);
  no_delay(fd);
  return fd;
}

// Bytes read from `from`, not yet written to `to`.
struct Flow {
  int from = -1, to = -1;
  std::vector<char> bytes = std::vector<char>(buffer_size);
  std::size_t head = 0, size = 0;
  bool eof = false;   // `from` said it sends no more
  bool shut = false;  // and `to` was told so (shutdown of its writing side)
};

struct Pair {
  std::size_t link = 0;
  int a = -1, b = -1;  // the node's side, the world node's side
  Flow up, down;
  bool dead = false;
};

// Reads what fits; false when the socket failed.
bool fill(Flow& f) {
  if (f.eof || f.size == f.bytes.size()) return true;
  if (f.head > 0 && f.size > 0) std::copy(f.bytes.begin() + f.head, f.bytes.begin() + f.head + f.size, f.bytes.begin());
  f.head = 0;
  const ssize_t n = recv(f.from, f.bytes.data() + f.size, f.bytes.size() - f.size, 0);
  if (n > 0) f.size += static_cast<std::size_t>(n);
  else if (n == 0) f.eof = true;
  else return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
  return true;
}

// Writes what the socket takes; false when it failed.
bool drain(Flow& f) {
  if (f.size > 0) {
    const ssize_t n = send(f.to, f.bytes.data() + f.head, f.size, MSG_NOSIGNAL);
    if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
    f.head += static_cast<std::size_t>(n);
    f.size -= static_cast<std::size_t>(n);
  }
  if (f.size == 0 && f.eof && !f.shut) {
    shutdown(f.to, SHUT_WR);
    f.shut = true;
  }
  return true;
}

short wanted(const Flow& out_of, const Flow& into) {
  short events = 0;
  if (!out_of.eof && out_of.size < out_of.bytes.size()) events |= POLLIN;
  if (into.size > 0) events |= POLLOUT;
  return events;
}

} // namespace

struct LinkRelay::State {
  std::uint16_t target = 0;
  std::vector<int> listeners;
  std::vector<std::uint16_t> ports;
  std::unique_ptr<std::atomic<bool>[]> cut;
  int wake[2] = {-1, -1};
  std::atomic<bool> stop{false};
  mutable std::mutex mutex;  // guards `pairs` against open_connections()
  std::list<Pair> pairs;
  std::thread thread;

  void poke() const {
    const char c = 0;
    [[maybe_unused]] const auto n = write(wake[1], &c, 1);
  }

  void accept_on(std::size_t link) {
    for (;;) {
      const int a = accept4(listeners[link], nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (a < 0) return;
      const int b = connect_to(target);
      if (b < 0) {
        close(a);
        continue;
      }
      no_delay(a);
      std::lock_guard lock(mutex);
      Pair& p = pairs.emplace_back();
      p.link = link;
      p.a = a;
      p.b = b;
      p.up.from = p.down.to = a;
      p.up.to = p.down.from = b;
    }
  }

  bool is_cut(std::size_t link) const { return cut[link].load(); }

  void loop() {
    std::vector<pollfd> fds;
    std::vector<std::size_t> listener_of;  // per entry of fds after the wake pipe: a listener's link, or npos
    std::vector<Pair*> pair_of;            // or its pair
    while (!stop) {
      fds.assign(1, pollfd{wake[0], POLLIN, 0});
      listener_of.assign(1, npos);
      pair_of.assign(1, nullptr);
      for (std::size_t i = 0; i < listeners.size(); ++i)
        if (!is_cut(i)) {
          fds.push_back({listeners[i], POLLIN, 0});
          listener_of.push_back(i);
          pair_of.push_back(nullptr);
        }
      for (auto& p : pairs) {
        if (is_cut(p.link)) continue;  // held: neither read, written, nor watched for a close
        fds.push_back({p.a, wanted(p.up, p.down), 0});
        fds.push_back({p.b, wanted(p.down, p.up), 0});
        listener_of.insert(listener_of.end(), 2, npos);
        pair_of.insert(pair_of.end(), 2, &p);
      }
      if (poll(fds.data(), fds.size(), -1) < 0 && errno != EINTR) return;
      if (fds[0].revents != 0) {
        char sink[64];
        while (read(wake[0], sink, sizeof sink) > 0) {
        }
      }
      for (std::size_t k = 1; k < fds.size(); ++k) {
        if (fds[k].revents == 0) continue;
        // A cut made while poll waited holds from now on: nothing polled before it moves.
        if (listener_of[k] != npos) {
          if (!is_cut(listener_of[k])) accept_on(listener_of[k]);
        } else if (!is_cut(pair_of[k]->link)) {
          serve(*pair_of[k], fds[k]);
        }
      }
      std::lock_guard lock(mutex);
      for (auto it = pairs.begin(); it != pairs.end();) {
        if (it->dead || (it->up.shut && it->down.shut)) {
          close(it->a);
          close(it->b);
          it = pairs.erase(it);
        } else {
          ++it;
        }
      }
    }
  }

  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  static void serve(Pair& p, const pollfd& fd) {
    if (p.dead) return;
    Flow& in = fd.fd == p.a ? p.up : p.down;    // read from this socket
    Flow& out = fd.fd == p.a ? p.down : p.up;   // written to it
    bool ok = true;
    if (fd.revents & (POLLIN | POLLHUP | POLLERR)) ok = fill(in) && drain(in);
    if (ok && (fd.revents & (POLLOUT | POLLERR))) ok = drain(out);
    if (!ok || (fd.revents & POLLERR) || ((fd.revents & POLLHUP) && !(fd.events & POLLIN))) p.dead = true;
  }
};

LinkRelay::LinkRelay(std::uint16_t target_port, std::size_t links) : state_(std::make_unique<State>()) {
  auto& s = *state_;
  s.target = target_port;
  s.cut = std::make_unique<std::atomic<bool>[]>(links);
  const auto close_all = [&s] {
    for (int fd : s.listeners) close(fd);
    for (int fd : s.wake)
      if (fd >= 0) close(fd);
  };
  try {
    for (std::size_t i = 0; i < links; ++i) {
      s.ports.push_back(0);
      s.listeners.push_back(listen_on_loopback(s.ports.back()));
      s.cut[i] = false;
    }
    if (pipe2(s.wake, O_CLOEXEC | O_NONBLOCK) != 0) throw std::runtime_error("the relay cannot make a pipe");
  } catch (...) {
    close_all();
    throw;
  }
  s.thread = std::thread([&s] { s.loop(); });
}

LinkRelay::~LinkRelay() {
  auto& s = *state_;
  s.stop = true;
  s.poke();
  s.thread.join();
  for (auto& p : s.pairs) {
    close(p.a);
    close(p.b);
  }
  for (int fd : s.listeners) close(fd);
  close(s.wake[0]);
  close(s.wake[1]);
}

std::uint16_t LinkRelay::port(std::size_t link) const { return state_->ports.at(link_index(link)); }

std::size_t LinkRelay::link_index(std::size_t link) const {
  if (link >= state_->ports.size())
    throw std::out_of_range("the relay has " + std::to_string(state_->ports.size()) + " links, not link " + std::to_string(link));
  return link;
}

void LinkRelay::cut(std::size_t link) {
  state_->cut[link_index(link)] = true;
  state_->poke();
}

void LinkRelay::heal(std::size_t link) {
  state_->cut[link_index(link)] = false;
  state_->poke();
}

std::size_t LinkRelay::open_connections(std::size_t link) const {
  std::lock_guard lock(state_->mutex);
  std::size_t n = 0;
  for (const auto& p : state_->pairs) n += p.link == link;
  return n;
}

} // namespace hemuro::cluster
