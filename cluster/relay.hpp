#pragma once
// A user-space TCP relay on loopback, in the launcher's process (`hemuro run --nodes`), between each
// robots node and the world node: the robots node of link i joins through port(i); every connection
// accepted there is forwarded, byte for byte both ways, to the world node's port. No root is needed.
//
// cut(i) makes a network partition of link i: the relay stops moving bytes both ways on its
// connections (and accepts no new one there), keeping every socket open. Each side then hears nothing
// (no heartbeat, no close) and closes its BASP connection after the connection timeout, as across a
// real partition; what was sent meanwhile waits in the relay's and the kernel's buffers, as TCP would
// retransmit it. heal(i) moves bytes again: the waiting bytes and the closes go through (by then to
// sockets already closed, unless the cut was shorter than the timeout, when they are merely late).
//
// One thread polls every socket; its sockets are close-on-exec (nodes the launcher starts later hold
// none of them). It ends, closing them all, with the relay.

#include <cstddef>
#include <cstdint>
#include <memory>

namespace hemuro::cluster {

class LinkRelay {
public:
  // Listens on 127.0.0.1 (a free port per link) and forwards to 127.0.0.1:target_port.
  // Throws std::runtime_error when a socket cannot be made.
  LinkRelay(std::uint16_t target_port, std::size_t links);
  ~LinkRelay();
  LinkRelay(const LinkRelay&) = delete;
  LinkRelay& operator=(const LinkRelay&) = delete;

  std::uint16_t port(std::size_t link) const;
  void cut(std::size_t link);
  void heal(std::size_t link);
  std::size_t open_connections(std::size_t link) const;  // pairs not yet closed on both sides

private:
  std::size_t link_index(std::size_t link) const;  // throws std::out_of_range
  struct State;
  std::unique_ptr<State> state_;
};

} // namespace hemuro::cluster
