#pragma once
// A guard in front of a node's BASP port when it runs without TLS: CAF 0.17.6's BASP trusts each
// frame's header (one frame that claims a 1.3 GB payload wedges its middleman), and hands an actor an
// empty message in place of one of a type it does not know, without a word. The guard listens at the node's address, relays every
// connection to the middleman's real port (bound on loopback), and reads what the peer sends frame by
// frame (cluster/basp_frame.hpp): only whole frames with a sane header reach BASP. A connection that
// breaks the rules (unknown operation or flags, a payload over the limit, a header BASP refuses, a
// first frame that is not a handshake, no handshake within `handshake_timeout`, an unreadable message
// to an actor) is closed with a line naming the peer and what was wrong; a message of a type the node
// does not know is dropped with a line, and the connection goes on.
//
// Memory: a connection holds at most one frame being assembled (what the peer sent of it, never what
// it claims), so at most max_connections × (max_payload + header) in all.

#include "cluster/address.hpp"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <set>
#include <string>

namespace hemuro::cluster {

struct BaspGuardOptions {
  std::size_t max_payload = std::size_t{64} << 20;  // [bytes] per frame
  std::size_t max_connections = 256;                // more are closed at once
  std::chrono::milliseconds handshake_timeout{5000};
  std::set<std::string> known_types;                // cluster/basp_frame.hpp: known_type_names
};

class BaspGuard {
public:
  // Listens at `listen` (port 0: a free one) and relays to 127.0.0.1:`upstream`; throws
  // std::runtime_error when it cannot listen there.
  BaspGuard(const Address& listen, std::uint16_t upstream, BaspGuardOptions options);
  ~BaspGuard();  // closes every connection
  BaspGuard(const BaspGuard&) = delete;
  BaspGuard& operator=(const BaspGuard&) = delete;

  std::uint16_t port() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace hemuro::cluster
