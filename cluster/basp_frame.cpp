#include "cluster/basp_frame.hpp"

#include <caf/actor_system_config.hpp>
#include <caf/binary_deserializer.hpp>
#include <caf/node_id.hpp>
#include <caf/type_nr.hpp>

#include <algorithm>
#include <cstdio>

namespace hemuro::cluster {

namespace {

using caf::io::basp::message_type;

constexpr std::size_t max_forwarding_stack = 256;
constexpr std::uint8_t known_flags = caf::io::basp::header::named_receiver_flag |
                                     caf::io::basp::header::select_connection_flag;

std::string number(unsigned long long x) { return std::to_string(x); }

std::string hex(unsigned x) {
  char text[8];
  std::snprintf(text, sizeof text, "0x%02x", x);
  return text;
}

} // namespace

std::variant<caf::io::basp::header, std::string> read_basp_header(const char* bytes) {
  caf::binary_deserializer source{nullptr, bytes, basp_header_size};
  caf::io::basp::header h;
  if (auto err = source(h)) return std::string{"an unreadable header"};
  return h;
}

bool is_dispatch(const caf::io::basp::header& h) {
  return h.operation == message_type::direct_message || h.operation == message_type::routed_message;
}

std::string basp_header_problem(const char* bytes, const caf::io::basp::header& h, std::size_t max_payload, bool first) {
  const auto op = static_cast<unsigned>(h.operation);
  if (op > static_cast<unsigned>(message_type::heartbeat)) return "unknown operation " + hex(op);
  if (bytes[1] != 0 || bytes[2] != 0) return "padding bytes not zero";
  if ((h.flags & ~known_flags) != 0) return "unknown flags " + hex(h.flags);
  const auto limit = first ? std::min(max_payload, max_handshake_payload) : max_payload;
  if (h.payload_len > limit)
    return "a payload of " + number(h.payload_len) + " bytes claimed (limit " + number(limit) + ")";
  if (!caf::io::basp::valid(h)) return "a header BASP refuses (operation " + to_string(h.operation) + ")";
  if (first && h.operation != message_type::client_handshake)
    return "its first frame is " + to_string(h.operation) + ", not a client handshake";
  return "";
}

std::variant<std::vector<std::string>, std::string> basp_message_types(const caf::io::basp::header& h,
                                                                       const char* payload, std::size_t size) {
  caf::binary_deserializer source{nullptr, payload, size};
  if (h.operation == message_type::routed_message) {
    caf::node_id from, to;
    if (source(from, to)) return std::string{"unreadable source and destination nodes"};
  }
  std::size_t stages = 0;
  if (source.begin_sequence(stages)) return std::string{"an unreadable forwarding stack"};
  if (stages > max_forwarding_stack) return "a forwarding stack of " + number(stages) + " actors";
  for (std::size_t i = 0; i < stages; ++i) {
    caf::actor_id id = 0;
    caf::node_id node;
    if (source(id, node)) return std::string{"an unreadable forwarding stack"};
  }
  if (source.end_sequence()) return std::string{"an unreadable forwarding stack"};
  std::uint16_t nr = 0;
  std::string name;
  if (source.begin_object(nr, name) || nr != 0 || name.rfind("@<>", 0) != 0)
    return std::string{"no message type names"};
  std::vector<std::string> names;
  for (std::size_t at = 3; at < name.size();) {
    if (name[at] != '+') return std::string{"malformed message type names"};
    const auto next = name.find('+', at + 1);
    names.push_back(name.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1));
    at = next == std::string::npos ? name.size() : next;
  }
  return names;
}

std::set<std::string> known_type_names(const caf::actor_system_config& cfg) {
  std::set<std::string> known;
  for (std::size_t i = 0; i + 1 < caf::type_nrs; ++i) known.insert(caf::numbered_type_names[i]);
  for (const auto& [name, factory] : cfg.value_factories_by_name) known.insert(name);
  return known;
}

std::optional<std::string> unknown_type(const std::vector<std::string>& names, const std::set<std::string>& known) {
  for (const auto& n : names)
    if (!known.count(n)) return n;
  return std::nullopt;
}

} // namespace hemuro::cluster
