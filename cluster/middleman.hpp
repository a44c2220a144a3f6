#pragma once
// The actor system of a node: CAF's middleman (BASP over TCP) loaded, every message type of every
// conversation announced (protocols/registry.hpp), and failure detection switched on. CAF 0.17 leaves
// heartbeats and the connection timeout off: a frozen peer (SIGSTOP) would then never be noticed, and a
// killed one only when the kernel resets its connection.
//
// Every node sends a heartbeat on each connection every `heartbeat_interval` and closes a connection on
// which nothing arrived for `connection_timeout`; closing it kills the proxies of the actors behind it,
// so every actor that watches one of them gets a down message (remote_link_unreachable). A peer that
// died or froze is therefore noticed within connection_timeout + heartbeat_interval (1.75 s), well
// inside the 3 s that issue 10 asks for; a killed one usually at once (the kernel closes its sockets).
//
// Automatic connections stay off (CAF 0.17's default, set here so that no configuration turns them
// on): a robots node then reaches another node's actors only through the world node, never by a
// connection of its own, so a cut of its link to the world node (cluster/relay.hpp) cuts it off.

#include <chrono>

namespace caf {
class actor_system_config;
}

namespace hemuro::cluster {

inline constexpr std::chrono::milliseconds heartbeat_interval{250};
inline constexpr std::chrono::milliseconds connection_timeout{1500};

// Loads the middleman and sets the heartbeat, the timeout and no automatic connections (the protocols are
// announced by the run).
void configure_middleman(caf::actor_system_config& cfg);

} // namespace hemuro::cluster
