#pragma once
// The dashboard's listening socket: this process's alone. cpp-httplib's default set SO_REUSEPORT, so
// that a second dashboard on the same port bound too and requests went to either at random; here
// only SO_REUSEADDR is set (a port in TIME_WAIT can be taken again), so a second one fails to bind.

#include <string>
#include <vector>

namespace hemuro::web::http {

struct Listener {
  int fd = -1;        // non-blocking, close-on-exec, listening
  int port = 0;       // the one bound (the one given, or the one picked for port 0)
};

// Throws std::runtime_error naming HOST:PORT and the cause ("Address already in use", ...).
Listener listen_exclusive(const std::string& host, int port);

// 0.0.0.0, :: (every address of the host).
bool is_wildcard(const std::string& host);

// The addresses of this host's interfaces that are up, others first and loopback last (IPv6 ones
// only when `ipv6`), to print where a wildcard bind can be reached.
std::vector<std::string> host_addresses(bool ipv6);

} // namespace hemuro::web::http
