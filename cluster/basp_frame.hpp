#pragma once
// What the BASP guard (cluster/basp_guard.hpp) checks in one BASP frame of CAF 0.17: a 32-byte header
// (caf/io/basp/header.hpp, read with CAF's own binary deserializer) and, for a message to an actor
// (direct or routed), the portable type names its payload begins with: a dispatch payload is
// [source and destination node: routed only] [forwarding stack] [message], and CAF 0.17 writes a
// message as type number 0, the string "@<>+NAME+NAME...", then the values.

#include <caf/io/basp/header.hpp>

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

namespace caf {
class actor_system_config;
}

namespace hemuro::cluster {

inline constexpr std::size_t basp_header_size = caf::io::basp::header_size;
inline constexpr std::size_t max_handshake_payload = 64 * 1024;  // [bytes] CAF's handshakes take well under 1 KiB

// The header at `bytes` (basp_header_size of them), or why it cannot be read.
std::variant<caf::io::basp::header, std::string> read_basp_header(const char* bytes);

// Why CAF's BASP must not see this header ("" when it may): an unknown operation, padding or flags, a
// payload over `max_payload`, a header CAF refuses (caf::io::basp::valid), or, on a connection's
// first frame, anything but a client handshake or a payload over max_handshake_payload.
std::string basp_header_problem(const char* bytes, const caf::io::basp::header& h, std::size_t max_payload, bool first);

// The portable type names of a direct or routed message's payload, in order, or why they cannot be read.
std::variant<std::vector<std::string>, std::string> basp_message_types(const caf::io::basp::header& h,
                                                                       const char* payload, std::size_t size);

// Whether `h` carries a message to an actor (its payload names types).
bool is_dispatch(const caf::io::basp::header& h);

// Every type name the actor system of `cfg` can read: CAF's built-in types and those announced.
std::set<std::string> known_type_names(const caf::actor_system_config& cfg);

// The first of `names` not in `known`, if any.
std::optional<std::string> unknown_type(const std::vector<std::string>& names, const std::set<std::string>& known);

} // namespace hemuro::cluster
