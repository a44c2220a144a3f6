#include "cluster/address.hpp"

#include <cctype>
#include <stdexcept>

namespace hemuro::cluster {

namespace {

bool host_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' || c == '_' || c == ':';
}

} // namespace

Address parse_address(const std::string& option, const std::string& text, bool allow_port_zero) {
  const auto fail = [&](const std::string& why) {
    return std::invalid_argument(option + " '" + text + "': " + why);
  };
  if (text.empty()) throw fail("expected [HOST:]PORT");
  if (text.size() > 300) throw fail("too long for an address");
  Address a;
  std::string port;
  if (text.front() == '[') {  // [v6]:port
    const auto close = text.find(']');
    if (close == std::string::npos || close + 1 >= text.size() || text[close + 1] != ':')
      throw fail("expected [IPV6]:PORT");
    a.host = text.substr(1, close - 1);
    port = text.substr(close + 2);
  } else if (const auto colon = text.rfind(':'); colon != std::string::npos) {
    a.host = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (a.host.find(':') != std::string::npos) throw fail("an IPv6 host goes in brackets: [::1]:PORT");
  } else {
    port = text;
  }
  if (a.host.empty()) throw fail("the host is empty");
  for (const char c : a.host)
    if (!host_char(c)) throw fail("the host holds a character no host name or address has");
  if (port.empty() || port.size() > 5) throw fail("port '" + port + "' is not a number from " +
                                                  (allow_port_zero ? "0" : "1") + " to 65535");
  unsigned long value = 0;
  for (const char c : port) {
    if (!std::isdigit(static_cast<unsigned char>(c)))
      throw fail("port '" + port + "' is not a number from " + (allow_port_zero ? "0" : "1") + " to 65535");
    value = value * 10 + static_cast<unsigned long>(c - '0');
  }
  if (value > 65535 || (value == 0 && !allow_port_zero))
    throw fail("port '" + port + "' is not a number from " + (allow_port_zero ? "0" : "1") + " to 65535");
  a.port = static_cast<std::uint16_t>(value);
  return a;
}

std::string to_string(const Address& a) {
  const bool v6 = a.host.find(':') != std::string::npos;
  return (v6 ? "[" + a.host + "]" : a.host) + ":" + std::to_string(a.port);
}

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

} // namespace hemuro::cluster
