#pragma once
// Raw TCP clients for the dashboard's tests: connected from a chosen loopback address (127.0.0.0/8 is
// all this machine's), sending what a test wants and reading what comes, with a hang guard.

#include <functional>
#include <string>

namespace hemuro::test {

inline constexpr int guard_ms = 10'000;  // far above what any answer needs

// A connected socket from `from` (an address of 127.0.0.0/8) to 127.0.0.1:port.
int connect_from(const std::string& from, int port);
void send_all(int fd, const std::string& bytes);
// What arrives until the peer closes, `stop` says enough, or `wait_ms` has passed.
std::string read_until(int fd, const std::function<bool(const std::string&)>& stop = {}, int wait_ms = guard_ms);
// One whole response: its head and its Content-Length body.
std::string one_response(int fd);
bool closed_by_peer(int fd, int wait_ms = guard_ms);

} // namespace hemuro::test
