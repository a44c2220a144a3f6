#pragma once
// A node's address on the command line: `[HOST:]PORT` (--listen; the host defaults to 127.0.0.1,
// loopback) or `HOST:PORT` (--join; the host may be left out for 127.0.0.1 too). IPv6 hosts in
// brackets: `[::1]:4242`.

#include <cstdint>
#include <string>

namespace hemuro::cluster {

struct Address {
  std::string host = "127.0.0.1";
  std::uint16_t port = 0;
};

// Throws std::invalid_argument naming the option and what is wrong ("--join 'x:y': port 'y' is not a
// number from 1 to 65535"). `allow_port_zero`: --listen 0 picks a free port.
Address parse_address(const std::string& option, const std::string& text, bool allow_port_zero);

std::string to_string(const Address& a);

// Whether `host` names the loopback interface (127.0.0.0/8, ::1, localhost).
bool is_loopback(const std::string& host);

} // namespace hemuro::cluster
