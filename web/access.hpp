#pragma once
// Who may use the dashboard: anyone on this machine when it listens on a
// loopback address; with a token (printed at start) on every request otherwise.

#include <optional>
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

inline constexpr std::size_t min_token_length = 16;
inline constexpr std::size_t max_token_length = 256;

// What is wrong with a token given by hand ("must be at least 16 characters (got 3)", ...), or nullopt:
// 16 to 256 of A-Z a-z 0-9 . _ ~ - (it travels in the address and in a cookie as it is).
std::optional<std::string> token_problem(std::string_view token);

// 128 random bits as 32 hexadecimal digits.
std::string new_token();

// Compares in time independent of where they differ.
bool token_matches(std::string_view expected, std::string_view given);

} // namespace hemuro::web
