// The launcher's relay on loopback: bytes both ways, closes passed on, and a cut that holds every byte
// and every close of its link (and only its link) until it heals.

#include "cluster/relay.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <thread>

namespace hemuro {
namespace {

sockaddr_in loopback(std::uint16_t port) { return {AF_INET, htons(port), {htonl(INADDR_LOOPBACK)}, {}}; }

// The world node's stand-in: a socket listening on 127.0.0.1.
class Target {
public:
  Target() {
    fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    auto a = loopback(0);
    socklen_t len = sizeof a;
    EXPECT_EQ(bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    EXPECT_EQ(listen(fd_, 8), 0);
    getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~Target() { close(fd_); }
  std::uint16_t port() const { return port_; }
  // A connection the relay made, or -1 when none came within `ms`.
  int accept_within(int ms) const {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, ms) != 1) return -1;
    return accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  }

private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

int connect_to(std::uint16_t port) {
  const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  const auto a = loopback(port);
  EXPECT_EQ(connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a), 0);
  return fd;
}

// What arrives on `fd` within `ms`: bytes, "" when nothing did, "<eof>" when it was closed.
std::string receive(int fd, int ms) {
  pollfd p{fd, POLLIN, 0};
  if (poll(&p, 1, ms) != 1) return "";
  char buf[4096];
  const ssize_t n = recv(fd, buf, sizeof buf, 0);
  if (n <= 0) return "<eof>";
  return {buf, static_cast<std::size_t>(n)};
}

void send_all(int fd, const std::string& bytes) {
  std::size_t sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n = send(fd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    ASSERT_GT(n, 0);
    sent += static_cast<std::size_t>(n);
  }
}

// A connection through the relay's link: the node's end and the world node's.
struct Ends {
  int node = -1, far = -1;
};

Ends connect_through(const cluster::LinkRelay& relay, std::size_t link, const Target& world) {
  Ends e;
  e.node = connect_to(relay.port(link));
  e.far = world.accept_within(2000);
  EXPECT_GE(e.far, 0) << "the relay did not connect to the target";
  return e;
}

// Waits up to 2 s for the relay to close its link's connections.
std::size_t open_after_closes(const cluster::LinkRelay& relay, std::size_t link) {
  for (int i = 0; i < 200 && relay.open_connections(link) > 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return relay.open_connections(link);
}

TEST(Relay, ForwardsBytesBothWaysAndPassesClosesOn) {
  Target world;
  cluster::LinkRelay relay(world.port(), 2);
  EXPECT_NE(relay.port(0), relay.port(1));
  const auto [node, far] = connect_through(relay, 1, world);
  ASSERT_GE(far, 0);
  // More than the relay's buffers hold, sent while the other side reads.
  std::string big(1 << 20, '\0');
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<char>(i * 7 + i / 4096);
  std::thread sender([&] { send_all(node, big); });
  std::string got;
  while (got.size() < big.size()) {
    const std::string part = receive(far, 2000);
    ASSERT_FALSE(part.empty() || part == "<eof>") << "after " << got.size() << " bytes";
    got += part;
  }
  sender.join();
  EXPECT_EQ(got, big);
  send_all(far, "pong");
  EXPECT_EQ(receive(node, 2000), "pong");
  close(node);
  EXPECT_EQ(receive(far, 2000), "<eof>");
  close(far);
  EXPECT_EQ(open_after_closes(relay, 1), 0u);
}

TEST(Relay, ACutHoldsBytesAndClosesBothWaysUntilItHealsAndOnlyOnItsLink) {
  Target world;
  cluster::LinkRelay relay(world.port(), 2);
  const auto [node, far] = connect_through(relay, 0, world);
  ASSERT_GE(far, 0);
  send_all(node, "before");
  EXPECT_EQ(receive(far, 2000), "before");

  relay.cut(0);
  send_all(node, "ping");
  send_all(far, "pong");
  EXPECT_EQ(receive(far, 300), "") << "a byte crossed the cut";
  EXPECT_EQ(receive(node, 300), "") << "a byte crossed the cut";
  close(node);  // the node gives up: across a partition, its close does not arrive either
  EXPECT_EQ(receive(far, 300), "");
  EXPECT_EQ(relay.open_connections(0), 1u) << "the relay keeps the world node's socket open";
  const int late = connect_to(relay.port(0));  // a new connection on the cut link gets nowhere
  EXPECT_EQ(world.accept_within(300), -1);

  // The other link is not cut.
  const auto [other, other_far] = connect_through(relay, 1, world);
  ASSERT_GE(other_far, 0);
  send_all(other, "hello");
  EXPECT_EQ(receive(other_far, 2000), "hello");

  relay.heal(0);
  EXPECT_EQ(receive(far, 2000), "ping") << "what was held goes through once healed";
  EXPECT_EQ(receive(far, 2000), "<eof>") << "and so does the close";
  const int late_far = world.accept_within(2000);
  EXPECT_GE(late_far, 0) << "the connection made during the cut reaches the world node after it";
  close(far);
  close(late);
  if (late_far >= 0) close(late_far);
  EXPECT_EQ(open_after_closes(relay, 0), 0u);
  close(other);
  close(other_far);
}

TEST(Relay, UnknownLinksAreRefused) {
  Target world;
  cluster::LinkRelay relay(world.port(), 1);
  EXPECT_THROW(relay.cut(1), std::out_of_range);
  EXPECT_THROW((void)relay.port(3), std::out_of_range);
}

} // namespace
} // namespace hemuro
