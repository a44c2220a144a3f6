#pragma once
// Who may use the dashboard: anyone on this machine when it listens on a
// loopback address; with a token (printed at start) on every request otherwise.

#include <string>
#include <string_view>
#include <variant>

namespace hemuro::web {

struct Endpoint {
  std::string host = "127.0.0.1";
  int port = 0;               // 0: any free port
};

// "[HOST:]PORT" (the host loopback when not given); an error message naming what is wrong otherwise.
std::variant<Endpoint, std::string> parse_endpoint(std::string_view text);

// 127.0.0.0/8, ::1 and localhost.
bool is_loopback(std::string_view host);

// 128 random bits as 32 hexadecimal digits.
std::string new_token();

// Compares in time independent of where they differ.
bool token_matches(std::string_view expected, std::string_view given);

} // namespace hemuro::web
