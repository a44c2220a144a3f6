#include "web/access.hpp"

#include <arpa/inet.h>

#include <cctype>
#include <charconv>
#include <cstdio>
#include <random>

namespace hemuro::web {

std::variant<Endpoint, std::string> parse_endpoint(std::string_view text) {
  Endpoint e;
  std::string_view port = text;
  if (const auto colon = text.rfind(':'); colon != std::string_view::npos) {
    e.host = std::string(text.substr(0, colon));
    if (e.host.size() >= 2 && e.host.front() == '[' && e.host.back() == ']') e.host = e.host.substr(1, e.host.size() - 2);
    if (e.host.empty()) return std::string("'" + std::string(text) + "': the host before ':' is empty");
    for (char c : e.host)
      if (static_cast<unsigned char>(c) <= ' ' || c == '/' || c == '?' || c == '#' || c == '@' || c == '[' || c == ']')
        return std::string("'" + std::string(text) + "': the host must be an address or a name ([::1] for IPv6)");
    port = text.substr(colon + 1);
  }
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), e.port);
  if (port.empty() || ec != std::errc{} || end != port.data() + port.size() || e.port < 0 || e.port > 65535)
    return std::string("'" + std::string(text) + "': the port must be a number from 0 to 65535");
  return e;
}

bool is_loopback(std::string_view host) {
  if (host == "localhost" || host == "::1") return true;
  in_addr v4{};
  const std::string h(host);
  return inet_pton(AF_INET, h.c_str(), &v4) == 1 && (ntohl(v4.s_addr) >> 24) == 127;
}

std::optional<std::string> token_problem(std::string_view token) {
  if (token.size() < min_token_length)
    return "must be at least " + std::to_string(min_token_length) + " characters (got " + std::to_string(token.size()) +
           "): a short token is guessed; leave --web-token out for a fresh random one";
  if (token.size() > max_token_length)
    return "must be at most " + std::to_string(max_token_length) + " characters (got " + std::to_string(token.size()) + ")";
  for (char c : token)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '~' && c != '-')
      return "may hold only letters, digits and . _ ~ - (it travels in the address and a cookie)";
  return std::nullopt;
}

std::string new_token() {
  std::random_device device;
  std::string token;
  for (int i = 0; i < 4; ++i) {
    char part[9];
    std::snprintf(part, sizeof part, "%08x", static_cast<unsigned>(device()));
    token += part;
  }
  return token;
}

bool token_matches(std::string_view expected, std::string_view given) {
  unsigned char diff = expected.size() == given.size() ? 0 : 1;
  for (std::size_t i = 0; i < expected.size(); ++i)
    diff |= static_cast<unsigned char>(expected[i] ^ (i < given.size() ? given[i] : 0));
  return diff == 0;
}

} // namespace hemuro::web
