#pragma once
// Mutual TLS between nodes (`--tls DIR`), through CAF's OpenSSL module (caf/openssl): every node holds a
// certificate signed by the run's certificate authority and checks its peer's against it, both ways
// (SSL_VERIFY_PEER | SSL_VERIFY_FAIL_IF_NO_PEER_CERT). A peer without a certificate of that authority
// is refused in the TLS handshake, before any byte reaches BASP; random bytes and truncated frames on
// the port fail there too (on a plain port, the BASP guard, cluster/basp_guard.hpp, keeps them from
// CAF 0.17.6's BASP, which one crafted frame can wedge).
//
// DIR holds three PEM files: ca.pem (the authority's certificate), cert.pem (this node's certificate,
// signed by it) and key.pem (this node's private key, unencrypted). docs/distributed.md shows how to
// make them with the openssl command.

#include <filesystem>

namespace caf {
class actor_system_config;
}

namespace hemuro::cluster {

struct TlsFiles {
  std::filesystem::path ca, cert, key;
  bool enabled() const { return !ca.empty(); }
};

// Checks that DIR holds the three files (regular, readable, at most 1 MiB each, PEM); throws
// std::invalid_argument naming the file and what is wrong.
TlsFiles tls_files(const std::filesystem::path& dir);

// Loads CAF's OpenSSL module with the files (after configure_middleman).
void configure_tls(caf::actor_system_config& cfg, const TlsFiles& files);

} // namespace hemuro::cluster
