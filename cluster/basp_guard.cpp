#include "cluster/basp_guard.hpp"

#include "cluster/basp_frame.hpp"

#include <spdlog/spdlog.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

namespace hemuro::cluster {

namespace {

using Clock = std::chrono::steady_clock;

constexpr std::size_t chunk = 64 * 1024;
constexpr std::size_t max_pending = 4 << 20;  // [bytes] queued for one side before the other is read no more
constexpr std::size_t max_kept = 1 << 20;     // [bytes] a buffer's capacity kept once a large frame went through
constexpr int lines_a_second = 20;

// A queue of bytes for one socket, written as far as the socket takes them.
struct Outbox {
  std::vector<char> bytes;
  std::size_t sent = 0;
  std::size_t pending() const { return bytes.size() - sent; }
  void add(const char* data, std::size_t n) { bytes.insert(bytes.end(), data, data + n); }
  bool flush(int fd) {  // false: the socket failed
    while (pending() > 0) {
      const auto n = ::send(fd, bytes.data() + sent, pending(), MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n < 0) return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
      sent += static_cast<std::size_t>(n);
    }
    bytes.clear();
    if (bytes.capacity() > max_kept) bytes.shrink_to_fit();
    sent = 0;
    return true;
  }
};

struct Connection {
  int peer = -1, up = -1;
  std::string who;
  std::vector<char> frame;  // what the peer sent of the frames not yet checked
  Outbox to_up, to_peer;
  bool handshaken = false, peer_eof = false, up_eof = false, dead = false;
  Clock::time_point opened = Clock::now();
  ~Connection() {
    if (peer >= 0) ::close(peer);
    if (up >= 0) ::close(up);
  }
};

std::string peer_name(const sockaddr_storage& a) {
  char host[INET6_ADDRSTRLEN] = "?";
  if (a.ss_family == AF_INET) {
    const auto& v4 = reinterpret_cast<const sockaddr_in&>(a);
    ::inet_ntop(AF_INET, &v4.sin_addr, host, sizeof host);
    return std::string{host} + ":" + std::to_string(ntohs(v4.sin_port));
  }
  const auto& v6 = reinterpret_cast<const sockaddr_in6&>(a);
  ::inet_ntop(AF_INET6, &v6.sin6_addr, host, sizeof host);
  return "[" + std::string{host} + "]:" + std::to_string(ntohs(v6.sin6_port));
}

int listen_at(const Address& at) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const auto port = std::to_string(at.port);
  if (const int rc = ::getaddrinfo(at.host.c_str(), port.c_str(), &hints, &found); rc != 0)
    throw std::runtime_error(std::string{"cannot resolve the host: "} + ::gai_strerror(rc));
  std::string why = "no address";
  int fd = -1;
  for (auto* a = found; a && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int on = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) != 0 || ::listen(fd, SOMAXCONN) != 0) {
      why = std::strerror(errno);
      ::close(fd);
      fd = -1;
    }
  }
  ::freeaddrinfo(found);
  if (fd < 0) throw std::runtime_error(why);
  return fd;
}

int connect_upstream(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return -1;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  const int on = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  return fd;
}

} // namespace

struct BaspGuard::Impl {
  BaspGuardOptions options;
  std::uint16_t upstream = 0;
  int listener = -1;
  int wake[2] = {-1, -1};
  std::uint16_t port = 0;
  std::vector<std::unique_ptr<Connection>> connections;
  Clock::time_point window = Clock::now();
  int shown = 0, suppressed = 0;
  std::thread thread;

  // At most lines_a_second lines a second: a flood of bad connections does not flood the log.
  void say(const std::string& line) {
    roll_window();
    if (shown++ < lines_a_second) spdlog::warn("BASP guard: {}", line);
    else ++suppressed;
  }
  void roll_window() {
    if (Clock::now() - window < std::chrono::seconds(1)) return;
    if (suppressed > 0) spdlog::warn("BASP guard: {} more such lines in the last second, not shown", suppressed);
    window = Clock::now();
    shown = suppressed = 0;
  }
  void close(Connection& c, const std::string& why) {
    if (c.dead) return;
    c.dead = true;
    say("closed the connection from " + c.who + ": " + why);
  }

  void accept_all() {
    for (int i = 0; i < 64; ++i) {
      sockaddr_storage a{};
      socklen_t len = sizeof a;
      const int fd = ::accept4(listener, reinterpret_cast<sockaddr*>(&a), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
      if (fd < 0) return;
      auto c = std::make_unique<Connection>();
      c->peer = fd;
      c->who = peer_name(a);
      const int on = 1;
      ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
      if (connections.size() >= options.max_connections) {
        say("refused a connection from " + c->who + ": " + std::to_string(connections.size()) + " are open");
        continue;
      }
      c->up = connect_upstream(upstream);
      if (c->up < 0) {
        say("cannot reach the node's middleman for " + c->who + ": " + std::strerror(errno));
        continue;
      }
      connections.push_back(std::move(c));
    }
  }

  // Moves every whole frame of c.frame that passes to c.to_up.
  void check_frames(Connection& c) {
    std::size_t at = 0;
    while (!c.dead && c.frame.size() - at >= basp_header_size) {
      const char* bytes = c.frame.data() + at;
      const auto read = read_basp_header(bytes);
      if (const auto* problem = std::get_if<std::string>(&read)) return close(c, *problem);
      const auto& h = std::get<caf::io::basp::header>(read);
      if (auto problem = basp_header_problem(bytes, h, options.max_payload, !c.handshaken); !problem.empty())
        return close(c, problem);
      const std::size_t size = basp_header_size + h.payload_len;
      if (c.frame.size() - at < size) break;
      bool pass = true;
      if (is_dispatch(h)) {
        const auto types = basp_message_types(h, bytes + basp_header_size, h.payload_len);
        if (const auto* problem = std::get_if<std::string>(&types)) return close(c, "a message with " + *problem);
        if (auto unknown = unknown_type(std::get<std::vector<std::string>>(types), options.known_types)) {
          say("dropped a message from " + c.who + " of a type this node does not know: '" + *unknown + "'");
          pass = false;
        }
      }
      if (pass) c.to_up.add(bytes, size);
      if (h.operation == caf::io::basp::message_type::client_handshake) c.handshaken = true;
      at += size;
    }
    c.frame.erase(c.frame.begin(), c.frame.begin() + static_cast<std::ptrdiff_t>(at));
    if (c.frame.capacity() > max_kept && c.frame.size() < chunk) c.frame.shrink_to_fit();
  }

  // Reads what one side of c has: the peer's bytes are checked frame by frame, the middleman's relayed.
  void read(Connection& c, bool from_peer) {
    char buf[chunk];
    const auto n = ::recv(from_peer ? c.peer : c.up, buf, sizeof buf, MSG_DONTWAIT);
    if (n < 0) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) c.dead = true;
      return;
    }
    if (n == 0) {
      (from_peer ? c.peer_eof : c.up_eof) = true;
      if (from_peer && !c.frame.empty())
        close(c, "it ended within a frame (" + std::to_string(c.frame.size()) + " bytes of it)");
      return;
    }
    if (from_peer) {
      c.frame.insert(c.frame.end(), buf, buf + n);
      check_frames(c);
      if (!c.dead && !c.to_up.flush(c.up)) c.dead = true;
    } else {
      c.to_peer.add(buf, static_cast<std::size_t>(n));
      if (!c.to_peer.flush(c.peer)) c.dead = true;
    }
  }

  void sweep() {
    roll_window();
    const auto now = Clock::now();
    for (auto& c : connections) {
      if (!c->dead && !c->handshaken && now - c->opened > options.handshake_timeout)
        close(*c, "no handshake within " + std::to_string(options.handshake_timeout.count()) + " ms");
      if ((c->peer_eof && c->to_up.pending() == 0) || (c->up_eof && c->to_peer.pending() == 0)) c->dead = true;
    }
    std::erase_if(connections, [](const auto& c) { return c->dead; });
  }

  void loop() {
    std::vector<pollfd> fds;
    for (;;) {
      fds.assign({{wake[0], POLLIN, 0}, {listener, POLLIN, 0}});
      for (auto& c : connections) {
        short peer = 0, up = 0;
        if (!c->peer_eof && c->to_up.pending() < max_pending) peer |= POLLIN;
        if (c->to_peer.pending() > 0) peer |= POLLOUT;
        if (!c->up_eof && c->to_peer.pending() < max_pending) up |= POLLIN;
        if (c->to_up.pending() > 0) up |= POLLOUT;
        fds.push_back({c->peer, peer, 0});
        fds.push_back({c->up, up, 0});
      }
      if (::poll(fds.data(), fds.size(), 200) < 0 && errno != EINTR) return;
      if (fds[0].revents) return;
      const std::size_t open = connections.size();  // those polled
      for (std::size_t i = 0; i < open; ++i) {
        auto& c = *connections[i];
        const auto peer = fds[2 + 2 * i].revents, up = fds[3 + 2 * i].revents;
        if (peer & (POLLIN | POLLHUP | POLLERR)) read(c, true);
        if (!c.dead && (up & (POLLIN | POLLHUP | POLLERR))) read(c, false);
        if (!c.dead && (peer & POLLOUT) && !c.to_peer.flush(c.peer)) c.dead = true;
        if (!c.dead && (up & POLLOUT) && !c.to_up.flush(c.up)) c.dead = true;
      }
      if (fds[1].revents & POLLIN) accept_all();
      sweep();
    }
  }
};

BaspGuard::BaspGuard(const Address& listen, std::uint16_t upstream, BaspGuardOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->options = std::move(options);
  impl_->upstream = upstream;
  impl_->listener = listen_at(listen);
  sockaddr_storage a{};
  socklen_t len = sizeof a;
  ::getsockname(impl_->listener, reinterpret_cast<sockaddr*>(&a), &len);
  impl_->port = ntohs(a.ss_family == AF_INET ? reinterpret_cast<sockaddr_in&>(a).sin_port
                                             : reinterpret_cast<sockaddr_in6&>(a).sin6_port);
  if (::pipe2(impl_->wake, O_NONBLOCK | O_CLOEXEC) != 0) {
    ::close(impl_->listener);
    throw std::runtime_error(std::strerror(errno));
  }
  impl_->thread = std::thread([impl = impl_.get()] { impl->loop(); });
}

BaspGuard::~BaspGuard() {
  const char stop = 1;
  (void)!::write(impl_->wake[1], &stop, 1);
  impl_->thread.join();
  impl_->connections.clear();
  ::close(impl_->listener);
  ::close(impl_->wake[0]);
  ::close(impl_->wake[1]);
}

std::uint16_t BaspGuard::port() const { return impl_->port; }

} // namespace hemuro::cluster
